/* The fine TR08 levitation magnet type (magnet_tr08_common.c for the
 * layout, states and channels; the kernel is include/maglev/tr08_magnet.h). */
#include "magnet/magnet_tr08.h"

static int compile(mgMagnetUnit* u, int* bad, char* msg, size_t n) {
  return mg_tr08_compile(u, 1, bad, msg, n);
}

const mgMagnetType mg_magnet_tr08_fine = {
    .name = "tr08_fine",
    .doc = "TR08 levitation magnet, one force per pole (reluctance network with fringing, leakage, saturation, eddy lag; seed 003 ref. [4])",
    .nparam = TR_NP,
    .param = mg_tr08_type_param,
    .ntable = TT_N,
    .table = mg_tr08_type_table,
    .min_points = 14,
    .max_points = 17,
    .drive = MG_DRIVE_VOLTAGE,
    .controller = "mpc",
    .compile = compile,
    .nstate = mg_tr08_nstate,
    .state_name = mg_tr08_state_name,
    .init = mg_tr08_init,
    .force = mg_tr08_force,
    .current = mg_tr08_current,
    .deriv = mg_tr08_deriv,
    .nchannel = MG_TR08_NCHANNEL,
    .channel = mg_tr08_channel_list,
    .channels = mg_tr08_channels,
    .work_create = mg_tr08_work_create,
    .work_free = mg_tr08_work_free,
    .nominal = mg_tr08_nominal,
    .coupled_points = 1,
    .sensor_point = mg_tr08_sensor_point,
    .coil_model = mg_tr08_coil_model,
};
