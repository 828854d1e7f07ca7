// torquesize: the inertial-parameter regressor of a trajectory.
//
// The rigid-body torques are linear in every body's inertial parameters, expressed where the
// dynamics use them (ts_joint_derived, in the body's joint frame F_i): the mass m, the first moment
// h = m c about F_i's origin and the inertia I_o about that origin, 10 numbers per body:
//
//   pi_i = [m, hx, hy, hz, Ixx, Ixy, Ixz, Iyy, Iyz, Izz]   (kg, kg m, kg m^2)   pi (10 n)
//
//   tau(q, qd, qdd) = Y(q, qd, qdd) pi + tau_0(q, qd, qdd)    (N m or N)  (n)
//
// Y (n x 10 n) holds the rigid-body torques (ts_dyn_rne) of one unit of each parameter alone, and
// tau_0 the rest of ts_dyn_inverse_ext: reflected rotor inertia, friction, springs and the
// external wrench, none of which depends on pi. Column c of Y is computed by recursive
// Newton-Euler on a copy of the model whose bodies are all zero except parameter c = 1 (Ixy = 1
// sets both off-diagonal elements I_o[0][1] = I_o[1][0]); the joint-side payload, actuator masses
// and shapes all enter through the derived parameters, so any change to those (link masses,
// COMs, inertias, densities, the payload) is a change of pi alone.
//
// A ts_regressor holds Y and tau_0 for every sample of one trajectory (10 n + 1 passes of the
// dynamics per sample at creation); a new set of parameters then costs a matrix-vector product.
#ifndef TORQUESIZE_REGRESSOR_H
#define TORQUESIZE_REGRESSOR_H

#include <stddef.h>

#include "torquesize/export.h"
#include "torquesize/model.h"
#include "torquesize/status.h"
#include "torquesize/trajectory.h"

#ifdef __cplusplus
extern "C" {
#endif

#define TS_REG_BODY 10  // inertial parameters per body

// pi (10 n) of model m from its derived fields (ts_model_update() must have run).
TS_API void ts_reg_params(double* pi, const ts_model* m);

typedef struct ts_regressor ts_regressor;

// Y and tau_0 of model m over every sample of tr (tr->ndof == m->n, ns >= 1; its wrench rows
// enter tau_0). The only call that allocates: 8 (10 n + 1) n ns bytes. TS_ERR_USAGE for NULLs or
// a mismatch, TS_ERR_NOMEM. The regressor is valid for any model of the same kinematics,
// rotor inertias, friction, springs and external wrench (only the inertial parameters may differ).
TS_API ts_status ts_reg_create(ts_regressor** out, const ts_model* m, const ts_traj* tr);
// Free; accepts NULL.
TS_API void ts_reg_destroy(ts_regressor* r);

// Samples and joints of the regressor.
TS_API size_t ts_reg_samples(const ts_regressor* r);
TS_API int ts_reg_joints(const ts_regressor* r);

// Column c (0 <= c < 10 n) of Y over the trajectory: (ns x n), sample k's joint j at k n + j.
TS_API const double* ts_reg_column(const ts_regressor* r, int c);
// tau_0 over the trajectory (ns x n).
TS_API const double* ts_reg_tau0(const ts_regressor* r);

// tau (ns x n) = Y pi + tau_0 over the whole trajectory. Allocates nothing.
TS_API void ts_reg_torques(const ts_regressor* r, double* tau, const double* pi);

// tau (ns x n) = tau_ref + Y dpi, skipping the columns where dpi is exactly 0 (a draw that
// changes one body costs 10 of the 10 n columns). tau and tau_ref may be the same array.
TS_API void ts_reg_torques_delta(const ts_regressor* r, double* tau, const double* tau_ref,
                                 const double* dpi);

#ifdef __cplusplus
}
#endif

#endif  // TORQUESIZE_REGRESSOR_H
