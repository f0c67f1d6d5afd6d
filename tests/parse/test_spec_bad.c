/* Every malformed model file under tests/data/bad/ must fail to load with
 * exactly the expected `file:line:column: key: message`. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "maglev/spec.h"

#define DIR MG_SOURCE_DIR "/tests/data/bad/"

typedef struct {
  const char* file;
  const char* expected;
} Case;

static const Case cases[] = {
    {"syntax.yaml",
     "syntax.yaml:5:1: YAML syntax error: did not find expected ',' or ']' while parsing a flow "
     "sequence"},
    {"typo.yaml", "typo.yaml:6:5: masss: unknown key in body 'frame' (did you mean 'mass'?)"},
    {"toplevel.yaml",
     "toplevel.yaml:2:1: bodys: unknown key in model file (did you mean 'bodies'?)"},
    {"bad_mass.yaml", "bad_mass.yaml:4:11: mass: must be > 0 (got -3)"},
    {"missing_mass.yaml", "missing_mass.yaml:3:5: mass: required key missing in body 'frame'"},
    {"bad_inertia.yaml", "bad_inertia.yaml:5:20: inertia: component 2 must be > 0 (got 0)"},
    {"bad_s0.yaml", "bad_s0.yaml:10:9: S0: must be > 0 (got 0)"},
    {"neg_stiffness.yaml", "neg_stiffness.yaml:9:20: stiffness: component 2 must be >= 0 (got -5)"},
    {"undef_param.yaml", "undef_param.yaml:3:6: k: undefined parameter 'kz' in 'kz*2'"},
    {"param_cycle.yaml", "param_cycle.yaml:2:6: a: circular parameter definition a -> b -> c -> a"},
    {"bad_ref.yaml", "bad_ref.yaml:9:12: body2: unknown body 'bogy' (did you mean 'bogie'?)"},
    {"bad_model.yaml",
     "bad_model.yaml:6:12: model: unknown magnet model 'single_pol' (did you mean "
     "'single_pole'?)"},
    {"bad_kappa.yaml", "bad_kappa.yaml:11:12: kappa: must be > 0 (got 0)"},
    {"neg_r.yaml", "neg_r.yaml:12:8: R: must be >= 0 (got -0.5)"},
    {"umax.yaml", "umax.yaml:14:11: Umax: voltage limit 15 V must exceed |U0| = 20 V"},
    {"no_f0.yaml", "no_f0.yaml:5:5: lev: single_pole magnet needs F0 > 0 (got 0)"},
    {"cant.yaml", "cant.yaml:10:11: cant: must be in (-90, 90) degrees (got 90)"},
    {"bad_dof.yaml",
     "bad_dof.yaml:6:14: dof: unknown degree of freedom 'rol' (did you mean 'roll'?)"},
    {"dup_name.yaml",
     "dup_name.yaml:4:12: name: duplicate body name 'frame' (first at dup_name.yaml:3)"},
    {"repeat0.yaml", "repeat0.yaml:5:21: count: must be a positive integer (got 0)"},
    {"profile.yaml",
     "profile.yaml:5:33: profile: time must be strictly increasing (t = 1.5 after t = 2)"},
    {"vec_len.yaml", "vec_len.yaml:6:15: position: expected a list of 3 numbers, got 2 items"},
    {"cycle_a.yaml",
     "cycle_b.yaml:2:11: file: include cycle: cycle_a.yaml -> cycle_b.yaml -> cycle_a.yaml"},
    {"deep0.yaml", "deep8.yaml:1:11: file: includes nested deeper than 8"},
    {"zero_axis.yaml", "zero_axis.yaml:9:11: axis: zero direction vector"},
    {"nonnumeric.yaml",
     "nonnumeric.yaml:4:11: mass: cannot parse expression '12 kg': unexpected 'kg' at position 4 "
     "(units are not written: every value is a number in SI units, docs/model-format.md "
     "\"Values\")"},
    {"wrong_type.yaml", "wrong_type.yaml:4:11: mass: expected a number or expression, got a list"},
    {"lateral.yaml",
     "lateral.yaml:10:14: lateral: must be perpendicular to axis (axis . lateral = 0.707107)"},
    {"rigid_key.yaml", "rigid_key.yaml:9:5: stiffness: unknown key in rigid connection 'fix'"},
    {"bad_line.yaml", "bad_line.yaml:13:11: line: unknown line 'rigth' (did you mean 'right'?)"},
    {"track_type.yaml",
     "track_type.yaml:2:9: type: unknown value 'elastic' (allowed: rigid, flexible)"},
    {"inc_param.yaml",
     "inc_param.yaml:4:18: mas: not a parameter of 'inc_param_sub.yaml' (did you mean 'mass'?)"},
    {"dup_point.yaml",
     "dup_point.yaml:16:23: point_names: duplicate magnet point name 'p1' (used by magnet 'a')"},
    {"bad_name.yaml",
     "bad_name.yaml:3:12: name: invalid name 'front bogie' (allowed characters: A-Z a-z 0-9 _ . "
     "-)"},
    {"no_scenario.yaml", "no_scenario.yaml:1:1: scenario: required key missing in model file"},
    {"bad_bool.yaml",
     "bad_bool.yaml:9:14: enabled: expected true, false, yes, no, on, off or a number (got "
     "'maybe')"},
    {"bad_index.yaml",
     "bad_index.yaml:11:12: body2: substitution {q/2} must be an integer (got 0.5)"},
    {"two_points.yaml",
     "two_points.yaml:8:13: points: model single_pole takes 1 point per magnet (got 2)"},
    {"magnet_key.yaml",
     "magnet_key.yaml:11:5: kapa: unknown key in magnet 'lev' (model single_pole) (did you mean "
     "'kappa'?)"},
    {"direction.yaml", "direction.yaml:3:30: direction: must be 1 or -1 (got 2)"},
    {"inc_missing.yaml", "inc_missing.yaml:3:11: file: cannot open 'nothere.yaml'"},
    {"bad_vehicle.yaml",
     "bad_vehicle.yaml:5:47: vehicle: unknown vehicle 'maglev2' (did you mean 'maglev1'?)"},
    {"speed_both.yaml", "speed_both.yaml:3:18: v_kmh: give either v or v_kmh, not both"},
    {"index_e.yaml", "index_e.yaml:4:31: index: 'e' is a predefined constant"},
    {"st_unknown_key.yaml",
     "st_unknown_key.yaml:7:5: mas: unknown key in structure (did you mean 'mass'?)"},
    {"st_rigid.yaml",
     "st_rigid.yaml:2:9: type: a rigid track cannot have a structure (use type: flexible, or omit "
     "type)"},
    {"st_flexible.yaml",
     "st_flexible.yaml:2:9: type: a flexible track needs a structure (track: structure:, see "
     "docs/structure-format.md)"},
    {"st_origin.yaml", "st_origin.yaml:3:3: structure_origin: the track has no structure to place"},
    {"st_param.yaml", "st_param.yaml:3:51: EI: undefined parameter 'Iy' in 'E*Iy'"},
    {"st_scalar.yaml", "st_scalar.yaml:2:14: structure: expected a map, got a scalar"},
    {"st_newmark.yaml",
     "st_newmark.yaml:7:14: newmark: (gamma, beta) = (0.4, 0.25) is not unconditionally stable "
     "(needs gamma >= 0.5 and beta >= (gamma + 1/2)^2/4 = 0.2025); set allow_unstable to override"},
    {"coupling_name.yaml",
     "coupling_name.yaml:3:13: coupling: unknown value 'monolitic' (did you mean 'monolithic'?)"},
    {"vehint_name.yaml",
     "vehint_name.yaml:2:53: vehicle_integrator: unknown value 'euler' (allowed: cvode, pim)"},
    {"relax_name.yaml",
     "relax_name.yaml:2:22: relaxation: unknown value 'aitkin' (did you mean 'aitken'?)"},
    {"noconverge.yaml",
     "noconverge.yaml:3:18: on_noconverge: unknown value 'ignore' (allowed: stop, warn)"},
    {"dt_zero.yaml", "dt_zero.yaml:5:7: dt: must be > 0 (got 0)"},
    {"coupling_tol.yaml", "coupling_tol.yaml:2:24: coupling_tol: must be > 0 (got -1e-08)"},
    {"omega.yaml", "omega.yaml:4:10: omega: must be in (0, 1] (got 1.5)"},
    {"omega_zero.yaml", "omega_zero.yaml:2:36: omega: must be in (0, 1] (got 0)"},
    {"maxit0.yaml", "maxit0.yaml:3:19: coupling_maxit: must be > 0 (got 0)"},
    {"maxit_frac.yaml", "maxit_frac.yaml:2:26: coupling_maxit: must be an integer (got 12.5)"},
    {"rail.yaml", "rail.yaml:11:11: rail: unknown value 'centre' (allowed: auto, left, right)"},
    {"rail_typo.yaml", "rail_typo.yaml:5:100: rail: unknown value 'rigth' (did you mean 'right'?)"},
    {"line_irr.yaml",
     "line_irr.yaml:8:11: lamda_min: unknown key in irregularity (did you mean 'lambda_min'?)"},
    {"line_irr_model.yaml",
     "line_irr_model.yaml:4:42: model: unknown PSD model 'fryba_verticl' (did you mean "
     "'fryba_vertical'?)"},
    {"line_irr_map.yaml", "line_irr_map.yaml:3:36: irregularities: expected a map, got a list"},
    {"line_irr_key.yaml",
     "line_irr_key.yaml:4:33: vertcal: unknown key in rails (did you mean 'vertical'?)"},
    {"track_irr_line.yaml",
     "track_irr_line.yaml:4:5: line: track-level irregularities use each line's index as its line "
     "(set line in lines[].irregularities instead)"},
    {"track_irr_param.yaml",
     "track_irr_param.yaml:5:13: length: undefined parameter 'lenght' in '2*lenght'"},
    {"track_irr_map.yaml", "track_irr_map.yaml:2:19: irregularities: expected a map, got a scalar"},
    {"line_irr_second.yaml",
     "line_irr_second.yaml:9:9: dx: must be < lambda_min/2 = 0.5 of vertical"},
    {"comfort_body.yaml", "comfort_body.yaml:5:25: body: unknown body 'cabn' (did you mean 'cabin'?)"},
    {"comfort_key.yaml",
     "comfort_key.yaml:5:32: pont: unknown key in comfort point 'floor' (did you mean 'point'?)"},
    {"comfort_dup.yaml",
     "comfort_dup.yaml:6:12: name: duplicate comfort point name 'floor' (first at "
     "comfort_dup.yaml:5)"},
    {"comfort_point.yaml", "comfort_point.yaml:5:39: point: expected a list of 3 numbers, got 2 items"},
    {"comfort_settle.yaml", "comfort_settle.yaml:3:21: settle: must be >= 0 (got -2)"},
    {"comfort_opt_key.yaml",
     "comfort_opt_key.yaml:3:13: windw: unknown key in scenario.comfort (did you mean 'window'?)"},
    {"start_bad.yaml",
     "start_bad.yaml:3:10: start: unknown value 'equilibrum' (did you mean 'equilibrium'?)"},
    {"missing.yaml", "missing.yaml: cannot open file: No such file or directory"},
};

/* remove every occurrence of the data directory from a message */
static void strip_dir(char* s) {
  size_t dl = strlen(DIR);
  char* p;
  while ((p = strstr(s, DIR)) != NULL) memmove(p, p + dl, strlen(p + dl) + 1);
}

static void expect_fail(const char* what, const char* file, int nset, const char* const* set,
                        const char* expected) {
  char path[1024], err[1024];
  snprintf(path, sizeof(path), "%s%s", DIR, file);
  mgSpec* s = mg_spec_load(path, nset, set, err, sizeof(err));
  if (s) {
    check_str(what, "(loaded without error)", expected);
    mg_spec_free(s);
    return;
  }
  strip_dir(err);
  check_str(what, err, expected);
}

int main(void) {
  int n = (int)(sizeof(cases) / sizeof(cases[0]));
  for (int i = 0; i < n; i++) expect_fail(cases[i].file, cases[i].file, 0, NULL, cases[i].expected);

  /* --set errors (C-level calls) */
  const char* s1[] = {"m_cr=5"};
  expect_fail("--set unknown", "set_base.yaml", 1, s1,
              "--set: unknown parameter 'm_cr' (did you mean 'm_car'?)");
  const char* s2[] = {"k"};
  expect_fail("--set syntax", "set_base.yaml", 1, s2, "--set: expected name=value (got 'k')");
  const char* s3[] = {"m_car=3", "k=zz*2"};
  expect_fail("--set undefined", "set_base.yaml", 2, s3,
              "--set: k: undefined parameter 'zz' in 'zz*2'");
  const char* s4[] = {"m_car=-2"};
  expect_fail("--set propagates", "set_base.yaml", 1, s4,
              "set_base.yaml:7:23: mass: must be > 0 (got -2)");

  /* the base file itself is valid; tiny and NULL error buffers are safe */
  char path[1024], tiny[8];
  snprintf(path, sizeof(path), "%s%s", DIR, "set_base.yaml");
  mgSpec* s = mg_spec_load(path, 0, NULL, tiny, sizeof(tiny));
  check_true("set_base.yaml loads", s != NULL);
  mg_spec_free(s);
  snprintf(path, sizeof(path), "%s%s", DIR, "bad_mass.yaml");
  s = mg_spec_load(path, 0, NULL, tiny, sizeof(tiny));
  check_true("truncated message is terminated", !s && strlen(tiny) == sizeof(tiny) - 1);
  s = mg_spec_load(path, 0, NULL, NULL, 0);
  check_true("NULL error buffer", s == NULL);
  return mg_check_done();
}
