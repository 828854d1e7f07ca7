// torquesize: simulation, the motion that given torques produce (SPEC.md Part 2, "simulate").
//
// A torque profile (what `torquesize torque` writes: t and tau.<joint>, optionally the motion
// q. qd. qdd. with --state) is played into the forward dynamics of forward.h. Between two samples
// the torque is the cubic through four samples, the two of the interval and two more chosen by
// ENO (of the stencils k-2..k+1, k-1..k+2, k..k+3 the one with the smallest third divided
// difference): O(dt^4) where the torque is smooth, and a kink at a sample (a segment's end) stays
// on its side instead of spreading as a spline's would. Where the profile's velocities are known
// (qd. columns, or a trajectory), a stencil does not mix samples at rest with samples in motion:
// Coulomb friction jumps there, so the interval where a joint leaves rest (or comes to it) is
// extrapolated from the four samples in motion beside it.
//
// Integration: classical RK4 (ts_fwd_rk4) with error control by step doubling. Each sample
// interval is integrated with m and with 2m equal steps; the local error of the finer result is
// estimated as |q_2m - q_m| / 15 (RK4 is fourth order) and m doubles until that is within the
// tolerance, or halves for the next interval when it is 32 times smaller. The largest and the
// summed estimates are reported; the sum bounds the global error where the motion does not
// amplify errors (gravity tips an arm that stands up, so over seconds it can grow).
#ifndef TORQUESIZE_SIMULATE_H
#define TORQUESIZE_SIMULATE_H

#include <stddef.h>

#include "torquesize/export.h"
#include "torquesize/forward.h"
#include "torquesize/model.h"
#include "torquesize/status.h"

#ifdef __cplusplus
extern "C" {
#endif

// A torque profile for a model of ndof joints.
typedef struct ts_torque_profile {
  int ndof;        // joints per sample
  size_t ns;       // samples (>= 2)
  double* t;       // time (s) (ns), strictly increasing
  double* tau;     // joint torques (N m or N) (ns x ndof)
  int has_q0;      // 1 when the file had q.<joint> columns: q0 is their first row
  int has_qd0;     // 1 when it had qd.<joint> columns
  double* q0;      // initial positions (ndof), 0 when not given
  double* qd0;     // initial velocities (ndof), 0 when not given
  double* wrench;  // (ns x 6) the external wrench at the tool per sample (fx fy fz mx my mz, base
                   // axes, moment about the tool point, as a trajectory's columns), or NULL
  unsigned char* rest;  // (ns x ndof) 1 where the profile's velocity is exactly 0 (Coulomb
                        // friction is off there and on beside it), or NULL when unknown
} ts_torque_profile;

// An empty profile of ns samples; NULL when out of memory.
TS_API ts_torque_profile* ts_torque_profile_create(int ndof, size_t ns);
// Free a profile; accepts NULL.
TS_API void ts_torque_profile_destroy(ts_torque_profile* p);

// Read a torque profile CSV for m ("-" reads standard input): a header naming t and tau.<joint>
// for every joint, optionally q.<joint> and qd.<joint> for every joint (the first row is the
// initial state), the external wrench fx fy fz mx my mz (all six or none; linear between samples;
// J' w is taken out of the torques), and any of the other columns `torque` writes (qdd., the
// terms, motor., flange., current., voltage., the reaction wrench), which are ignored. Blank lines
// and '#' comments are skipped. Errors are "FILE:LINE[:COL]: error: ..." in err (TS_ERR_INPUT,
// TS_ERR_IO).
TS_API ts_status ts_torque_profile_load(ts_torque_profile** out, const char* path,
                                        const ts_model* m, char* err, size_t err_sz);

//------------------------------------------------------------------------------------------------
// Running a profile
//------------------------------------------------------------------------------------------------

// The largest torque joint j can apply at joint speed qd when asked for tau (N m or N, > 0,
// INFINITY when nothing limits it): the actuator's peak, and with a motor model its peak torque,
// the drive's peak current (kt I) and the voltage-limited line kt (V - ke |w_m|) / R at the motor
// speed w_m = N qd (V the drive's bus voltage, else the model's bus), through the gear: N eta T
// where the motor drives the load (tau qd >= 0), N T / eta where the load drives the motor (the
// line is then kt (V + ke |w_m|) / R). The rotor's own torque is not taken out of it.
TS_API double ts_sim_torque_limit(const ts_model* m, int j, double qd, double tau);

typedef struct ts_sim_options {
  double tol;     // local error allowed per sample interval (rad or m); 0: 1e-10
  int max_steps;  // most RK4 steps per sample interval; 0: 1024
  int saturate;   // 1: clip each torque to ts_sim_torque_limit at the simulated speed
  double dt;      // > 0: write the motion every dt (s) from t[0] instead of at the samples
  // feedback about a reference motion (NULL for none, open loop): ref_q, ref_qd, ref_qdd (ns x n,
  // at the profile's samples, interpolated between them as quintic Hermite curves) and per
  // joint gains kp (N m/rad or N/m) and kd (N m s/rad or N s/m): tau + kp (q_ref - q) +
  // kd (qd_ref - qd) is applied (and clipped when saturating)
  const double *ref_q, *ref_qd, *ref_qdd;
  const double *kp, *kd;
} ts_sim_options;

typedef struct ts_sim_stats {
  double err_max;            // largest local error estimate of one sample interval (rad or m)
  double err_sum;            // their sum over the run
  int steps_min, steps_max;  // fewest and most RK4 steps taken in one interval
  size_t missed;             // intervals whose estimate stayed above tol at max_steps (not finite: infinite)
  size_t steps;              // RK4 steps taken, the discarded coarse ones included
  size_t saturated;          // output samples at which some joint's torque was clipped
} ts_sim_stats;

// Output samples ts_sim_run writes for p and o: p->ns, or with o->dt > 0 the count of
// t[0] + k dt <= t[ns - 1]; 0 when that is 10^9 or more (too small a dt).
TS_API size_t ts_sim_samples(const ts_torque_profile* p, const ts_sim_options* o);

// Run profile p on m from (q0, qd0) (n each; NULL for p's own initial state): the motion at every
// output sample (see ts_sim_samples) into t_out (ns_out), q, qd, qdd (ns_out x n), and when sat
// is not NULL 1/0 per sample and joint (ns_out x n) for a clipped torque. Allocates its
// workspace once (TS_ERR_NOMEM); TS_ERR_USAGE when p->ndof != m->n.
TS_API ts_status ts_sim_run(const ts_model* m, const ts_torque_profile* p, const ts_sim_options* o,
                            const double* q0, const double* qd0, double* t_out, double* q,
                            double* qd, double* qdd, unsigned char* sat, ts_sim_stats* stats);

#ifdef __cplusplus
}
#endif

#endif  // TORQUESIZE_SIMULATE_H
