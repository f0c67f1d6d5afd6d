/* Values of the output channels after mg_forward_outputs. */
#include <math.h>

#include "maglev/data.h"
#include "maglev/structure.h"
#include "vehicle/forward_internal.h"

double mg_channel_value(const mgModel* m, const mgData* d, int k) {
  const mgChannel* c = &m->chan[k];
  switch (c->kind) {
    case MG_CH_VEH0_S: return d->veh_s[0];
    case MG_CH_VEH_V: return d->veh_v[0];
    case MG_CH_KINETIC: return d->kinetic;
    case MG_CH_BODY_U: return d->body_u[c->index];
    case MG_CH_BODY_V: return d->body_v[c->index];
    case MG_CH_BODY_A: return d->body_a[c->index];
    case MG_CH_MAG_GAP: return d->kin[c->index].gap;
    case MG_CH_MAG_GAPDOT: return d->kin[c->index].gapdot;
    case MG_CH_MAG_FORCE: return d->fa[c->index];
    case MG_CH_MAG_LATFORCE: return d->fl[c->index];
    case MG_CH_MAG_ACCEL: return d->kin[c->index].accel;
    case MG_CH_MAG_UNIT: return d->unit_chan[c->index];
    case MG_CH_CONTACT_N: return d->contact_N[c->index];
    case MG_CH_CONN_F: return d->conn_f[c->index];
    case MG_CH_CONN_D: return d->conn_d[c->index];
    case MG_CH_MAG_IRR: return d->pt_irr[c->index];
    case MG_CH_MAG_DIRR: return d->pt_dirr[c->index];
    case MG_CH_MAG_BEAM: return d->pt_beam[c->index];
    case MG_CH_VEH_S: return d->veh_s[c->index];
    case MG_CH_TRACK_FRAME:
      return mg_track_frame_channel(m, d, c->index / MG_TF_NKIND, c->index % MG_TF_NKIND);
    case MG_CH_ST_UNDER: return mg_guideway_under(m, d, c->index);
    case MG_CH_LON: return d->lon_out[c->index];
    case MG_CH_PROP: return d->prop_out[c->index];
    case MG_CH_RES: return d->res_out[c->index];
    case MG_CH_LON_STATE: return d->lon_xs[c->index];
    case MG_CH_COMFORT_A: return mg_comfort_point_accel(m, d, c->index / 3, c->index % 3);
    case MG_CH_ST_OUT: {
      double o[6];
      if (!d->st_valid || mg_struct_output_eval(m->st, c->index / 6, d->st_Y, d->st_V, d->st_A, o))
        return NAN;
      /* structure axes (z down, y right) to track axes (z up, y left) */
      return -o[c->index % 6];
    }
    default: return 0;
  }
}

double mg_gap_rigid(const mgModel* m, int p, const double* x) {
  int u = m->pt_mag[p], b = m->mag_body[u];
  double w[3];
  if (b >= 0 && m->body_exact[b])
    mg_exact_point(m, b, &m->pt_body[3 * p], x, x + m->z.ndof, NULL, w, NULL, NULL);
  else
    mg_map_apply(m->pt_map[p].P, m->pt_map[p].dof, x, w);
  const double *axis = &m->mag_axis[3 * u], S0 = m->mag_unit[u].S0;
  if (m->mag_gap_model[u] == MG_GAP_VECTOR) { /* seed 001 eq. (7) */
    double ry = S0 * axis[1] - w[1], rz = S0 * axis[2] - w[2];
    return sqrt(ry * ry + rz * rz);
  }
  return S0 - mg_dot3(axis, w);
}
