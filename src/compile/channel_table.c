/* The output channel families: one row per channel kind with its name
 * pattern, unit, meaning and the condition under which a model has it. The
 * one source of `maglev channels` (per-channel meaning) and of the tables in
 * docs/channels.md (`maglev channels --families`); the unit channels of the
 * magnet models and controllers come from their type tables (mgMagnetChannel.doc). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "maglev/data.h"
#include "maglev/model.h"
#include "maglev/structure.h"
#include "maglev/suggest.h"

static const mgChannelFamily families[] = {
    {MG_CH_VEH0_S, "vehicle.s", "m", "chainage of the first vehicle's frame along its guideway line",
     "always"},
    {MG_CH_VEH_V, "vehicle.v", "m/s", "speed of the first vehicle along the track", "always"},
    {MG_CH_KINETIC, "energy.kinetic", "J",
     "kinetic energy of the bodies' motion relative to their track-following frames "
     "(a prescribed motion along the track excluded, a free vehicle's included)",
     "always"},
    {MG_CH_VEH_S, "VEHICLE.s", "m", "chainage of each vehicle's frame", "more than one vehicle"},
    {MG_CH_ST_OUT, "STRUCTURE.OUTPUT.z, .y, .vz, .vy, .az, .ay", "m, m/s, m/s^2",
     "displacement, velocity and acceleration of a structure output point in track axes "
     "(z up, y to the left)",
     "a flexible structure with `outputs`"},
    {MG_CH_ST_UNDER, "STRUCTURE.under.span, .z, .vz, .az", "-, m, m/s, m/s^2",
     "the span carrying the first vehicle: its index (from 0; -1 off the structure) and its "
     "midspan displacement, velocity and acceleration (z up)",
     "a `modal_spans` structure"},
    {MG_CH_BODY_U, "BODY.x, .y, .z, .roll, .pitch, .yaw", "m, rad",
     "displacement and rotation of the body's CG from its nominal position in the "
     "track-following frame (x forward, y to the left, z up)",
     "each coordinate the body can move in"},
    {MG_CH_BODY_V, "BODY.vx, .vy, .vz, .vroll, .vpitch, .vyaw", "m/s, rad/s",
     "velocity of the body's CG relative to the track-following frame", "as BODY.x ..."},
    {MG_CH_BODY_A, "BODY.ax, .ay, .az, .aroll, .apitch, .ayaw", "m/s^2, rad/s^2",
     "acceleration of the body's CG relative to the track-following frame", "as BODY.x ..."},
    {MG_CH_TRACK_FRAME, "BODY.ay_uncomp, .ay_comp, .az_uncomp", "m/s^2",
     "track-frame (TSC) accelerations: lateral specific force in the track plane (felt by a "
     "passenger), lateral acceleration relative to the TSC, normal specific force minus g",
     "a `track: geometry:`"},
    {MG_CH_COMFORT_A, "COMFORT.ax, .ay, .az", "m/s^2",
     "acceleration of a comfort point (a point fixed to a body) in the track-following frame "
     "(x forward, y to the left, z up), with the track-frame terms of a `track: geometry:`; "
     "its ride-comfort indices are in summary.json (docs/comfort.md)",
     "each entry of `comfort_points`"},
    {MG_CH_MAG_GAP, "POINT.gap", "m", "air gap at a magnet force point (S0 at the nominal state)",
     "every magnet point"},
    {MG_CH_MAG_GAPDOT, "POINT.gapdot", "m/s", "rate of change of the gap", "every magnet point"},
    {MG_CH_MAG_FORCE, "POINT.force", "N",
     "magnet force along the unit's axis (positive: attraction, closing the gap)",
     "every magnet point"},
    {MG_CH_MAG_LATFORCE, "POINT.lateral_force", "N",
     "lateral magnet force along the unit's lateral direction",
     "magnet models with a lateral force"},
    {MG_CH_MAG_IRR, "POINT.irr", "m", "guideway irregularity seen by the point along the magnet axis",
     "the point's line has irregularities"},
    {MG_CH_MAG_DIRR, "POINT.dirr", "-", "slope of that irregularity along the track, d(irr)/ds",
     "as POINT.irr"},
    {MG_CH_MAG_BEAM, "POINT.beam", "m", "structure displacement under the point along the magnet axis",
     "the point's line is on a flexible structure"},
    {MG_CH_MAG_ACCEL, "POINT.accel", "m/s^2",
     "acceleration of the point along the magnet axis as fed back to the controller (ideal or "
     "accelerometer)",
     "controllers with acceleration feedback"},
    {MG_CH_MAG_UNIT, "UNIT.SUFFIX", "per channel",
     "magnet model and controller channels of a magnet unit (next table)", "every magnet unit"},
    {MG_CH_CONTACT_N, "CONTACT.N1, .N2, ...", "N", "normal force at each contact point (0 when open)",
     "every contact point"},
    {MG_CH_CONN_F, "CONNECTION.fx, .fy, .fz", "N",
     "force of a spring-damper connection on its body2, vehicle axes",
     "each axis with a stiffness, damping or preload"},
    {MG_CH_CONN_D, "CONNECTION.dx, .dy, .dz", "m",
     "deflection of a spring-damper connection: the body2 point relative to the body1 point",
     "as CONNECTION.fx ..."},
    {MG_CH_LON,
     "VEHICLE.speed, .accel, .target_speed, .force, .grade_force, .kinetic, .potential, .roll, "
     ".pitch, .yaw",
     "m/s, m/s^2, N, J, rad",
     "free vehicle (docs/longitudinal.md): speed along the track and its rate, the control "
     "centre's target, the sum of the x forces, the gravity component of the grade, kinetic and "
     "potential energy, the guideway's superelevation, grade angle and heading at its origin",
     "a vehicle with speed mode free"},
    {MG_CH_PROP,
     "UNIT.command, .force, .brake, .P_conv, .P_in, .current, .emf, .voltage, .psi, .delta, "
     ".excitation, .limited",
     "N, W, A, V, rad, -",
     "propulsion unit: the speed controller's command, thrust, supplementary brake, converted and "
     "terminal power (negative: regenerating), stator current, induced and terminal voltage, "
     "current and load angles, excitation current, 1 when the command is not delivered",
     "every propulsion unit"},
    {MG_CH_RES, "RESISTANCE.force, .power", "N, W",
     "running resistance (Davis law, aerodynamic and eddy-current drag) and its dissipated power",
     "every resistance"},
    {MG_CH_LON_STATE,
     "UNIT.energy_conv, .energy_drawn, .energy_recovered, .energy_loss, .energy_brake, "
     "RESISTANCE.energy, UNIT.CONTROLLER_STATE",
     "J",
     "energies integrated over the run: converted, drawn from and fed back to the supply, copper "
     "losses, supplementary brake, dissipated by a resistance; the speed controller's states",
     "every propulsion unit and resistance"},
};
#define NFAM ((int)(sizeof(families) / sizeof(families[0])))

int mg_channel_family_count(void) { return NFAM; }

const mgChannelFamily* mg_channel_family_get(int i) { return i >= 0 && i < NFAM ? &families[i] : NULL; }

const mgChannelFamily* mg_channel_family_of(int kind) {
  for (int i = 0; i < NFAM; i++)
    if (families[i].kind == kind) return &families[i];
  return NULL;
}

static const char* const axis_words[6] = {"along x (forward)", "along y (to the left)",
                                          "along z (up)",      "about x (roll)",
                                          "about y (pitch)",   "about z (yaw)"};
static const char* const tf_words[MG_TF_NKIND] = {
    "lateral specific force in the track plane (felt by a passenger)",
    "lateral acceleration relative to the track frame (TSC)",
    "normal specific force minus g (0 at rest on level track)"};
static const char* const st_words[6] = {"vertical displacement (z up)",
                                        "lateral displacement (y to the left)",
                                        "vertical velocity", "lateral velocity",
                                        "vertical acceleration", "lateral acceleration"};
static const char* const under_words[4] = {"index of the span carrying the first vehicle",
                                           "midspan displacement of that span (z up)",
                                           "midspan velocity of that span",
                                           "midspan acceleration of that span"};

static const char* const lon_words[MG_LON_NOUT] = {
    "speed along the track", "acceleration along the track",
    "the control centre's target speed", "sum of the x forces (grade included)",
    "gravity component of the grade", "kinetic energy of the longitudinal motion",
    "potential energy sum m g z", "superelevation at the origin (roll)",
    "grade angle at the origin (pitch)", "heading of the running direction (yaw)"};
static const char* const prop_words[MG_PROP_NOUT] = {
    "thrust command of the speed controller", "thrust F_prop", "supplementary brake force",
    "converted power P_conv (negative: regenerating)", "terminal power (negative: fed back)",
    "stator current I_A (rms per phase)", "induced voltage E_A (rms per phase)",
    "terminal voltage V_P (rms per phase)", "angle psi of I_A against E_A",
    "load angle delta of V_P against E_A", "excitation current I_e",
    "1 when the command was not delivered"};

/* the meaning of longitudinal state i (from lon_x) */
static const char* lon_state_words(const mgModel* m, int i) {
  static const char* const e[MG_PROP_NENERGY] = {
      "energy converted, integral of P_conv", "energy drawn from the supply",
      "energy fed back to the supply", "copper losses", "energy of the supplementary brake"};
  int st = m->lon_x + i;
  for (int u = 0; u < m->z.nprop; u++) {
    int k = st - m->prop_x[u];
    if (k >= 0 && k < m->prop_nzc[u]) return "speed controller state";
    if (k >= m->prop_nzc[u] && k < m->prop_nzc[u] + MG_PROP_NENERGY) return e[k - m->prop_nzc[u]];
  }
  for (int r = 0; r < m->z.nres; r++)
    if (st == m->res_x[r]) return "energy dissipated by the resistance";
  return "longitudinal state";
}

/* the magnet unit and its type/channel for a unit channel at offset idx */
static const mgMagnetChannel* unit_channel(const mgModel* m, int idx, int* unit, int* is_ctrl) {
  for (int u = 0; u < m->z.nmag; u++) {
    const mgMagnetType* t = m->mag_unit[u].type;
    const mgControllerType* c = m->mag_ctrl[u].type;
    int k = idx - m->mag_ch0[u];
    int nt = t->nchannel, nc = c ? c->nchannel : 0;
    if (k < 0 || k >= nt + nc) continue;
    *unit = u;
    *is_ctrl = k >= nt;
    return k < nt ? &t->channel[k] : &c->channel[k - nt];
  }
  return NULL;
}

int mg_channel_describe(const mgModel* m, int k, char* buf, size_t bufsz) {
  if (!m || k < 0 || k >= m->nchan || !buf || bufsz == 0) return -1;
  const mgChannel* c = &m->chan[k];
  const mgChannelFamily* f = mg_channel_family_of(c->kind);
  int i = c->index;
  switch (c->kind) {
    case MG_CH_BODY_U:
    case MG_CH_BODY_V:
    case MG_CH_BODY_A: {
      static const char* const what[3] = {"displacement", "velocity", "acceleration"};
      int a = i % 6;
      snprintf(buf, bufsz, "%s%s of body '%s' %s, relative to its track-following frame",
               a < 3 ? "" : "angular ", what[c->kind - MG_CH_BODY_U], m->body_name[i / 6],
               axis_words[a]);
      break;
    }
    case MG_CH_TRACK_FRAME:
      snprintf(buf, bufsz, "%s, body '%s'", tf_words[i % MG_TF_NKIND], m->body_name[i / MG_TF_NKIND]);
      break;
    case MG_CH_MAG_GAP:
    case MG_CH_MAG_GAPDOT:
    case MG_CH_MAG_FORCE:
    case MG_CH_MAG_LATFORCE:
    case MG_CH_MAG_IRR:
    case MG_CH_MAG_DIRR:
    case MG_CH_MAG_BEAM:
    case MG_CH_MAG_ACCEL: {
      int u = m->pt_mag[i];
      snprintf(buf, bufsz, "%s; point '%s' of magnet unit '%s' (model %s)", f ? f->meaning : "",
               m->pt_name[i], m->mag_name[u], m->mag_unit[u].type->name);
      break;
    }
    case MG_CH_MAG_UNIT: {
      int u = 0, is_ctrl = 0;
      const mgMagnetChannel* mc = unit_channel(m, i, &u, &is_ctrl);
      if (!mc) return -1;
      snprintf(buf, bufsz, "%s; magnet unit '%s' (%s %s)", mc->doc ? mc->doc : mc->suffix,
               m->mag_name[u], is_ctrl ? "controller" : "model",
               is_ctrl ? m->mag_ctrl[u].type->name : m->mag_unit[u].type->name);
      break;
    }
    case MG_CH_CONTACT_N: {
      int ct = m->cpt_contact[i], first = i;
      while (first > 0 && m->cpt_contact[first - 1] == ct) first--;
      snprintf(buf, bufsz, "normal force at point %d of contact '%s' (0 when open)", i - first + 1,
               m->contact_name[ct]);
      break;
    }
    case MG_CH_CONN_F:
    case MG_CH_CONN_D:
      snprintf(buf, bufsz, "%s of spring-damper '%s' %s (vehicle axes)",
               c->kind == MG_CH_CONN_F ? "force on body2" : "deflection (body2 point relative to body1 point)",
               m->conn_name[i / 3], axis_words[i % 3]);
      break;
    case MG_CH_ST_OUT:
      snprintf(buf, bufsz, "%s of output point '%s' of structure '%s', track axes", st_words[i % 6],
               mg_struct_output_name(m->st, i / 6), mg_struct_name(m->st));
      break;
    case MG_CH_ST_UNDER:
      snprintf(buf, bufsz, "%s (structure '%s')", under_words[i % 4], mg_struct_name(m->st));
      break;
    case MG_CH_VEH_S:
      snprintf(buf, bufsz, "chainage of vehicle '%s'", m->veh_name[i]);
      break;
    case MG_CH_LON:
      snprintf(buf, bufsz, "%s of free vehicle '%s'", lon_words[i % MG_LON_NOUT],
               m->veh_name[i / MG_LON_NOUT]);
      break;
    case MG_CH_PROP: {
      int u = i / MG_PROP_NOUT;
      snprintf(buf, bufsz, "%s; propulsion unit '%s' (%s, controller %s)",
               prop_words[i % MG_PROP_NOUT], m->prop_name[u], m->prop_unit[u].type->name,
               m->prop_ctrl[u].type->name);
      break;
    }
    case MG_CH_RES:
      snprintf(buf, bufsz, "%s of resistance '%s'",
               i % 2 ? "power dissipated by the running resistance" : "running resistance force",
               m->res_name[i / 2]);
      break;
    case MG_CH_LON_STATE:
      snprintf(buf, bufsz, "%s (longitudinal state %s)", lon_state_words(m, i),
               m->state_name[m->lon_x + i]);
      break;
    case MG_CH_COMFORT_A: {
      const double* p = &m->cft_point[3 * (i / 3)];
      snprintf(buf, bufsz, "acceleration of comfort point '%s' (body '%s' at [%g, %g, %g] m from its CG) %s",
               m->cft_name[i / 3], m->body_name[m->cft_body[i / 3]], p[0], p[1], p[2],
               axis_words[i % 3]);
      break;
    }
    default:
      snprintf(buf, bufsz, "%s", f ? f->meaning : "");
      break;
  }
  return 0;
}

const char* mg_channel_suggest(const mgModel* m, const char* name) {
  if (!m || !name || m->nchan == 0) return NULL;
  const char** list = malloc(((size_t)m->nchan + 1) * sizeof(char*));
  if (!list) return NULL;
  for (int k = 0; k < m->nchan; k++) list[k] = m->chan[k].name;
  list[m->nchan] = NULL;
  const char* s = mgu_did_you_mean(name, list);
  free(list);
  return s;
}
