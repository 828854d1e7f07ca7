// Tests of the drive train (drivetrain.h and the drive-train metrics of sizing.h) against closed
// forms written out here: a maker's life formula worked by hand, the winding's first-order rise,
// the voltage at a known point, a bearing's loads on a horizontal arm, a free-body balance of
// every link of a random chain, and the bus energy of one joint.
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "test_main.h"
#include "test_close.h"
#include "test_shell.h"
#include "test_readme.h"
#include "torquesize/torquesize.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

static const double RPM = 2.0 * M_PI / 60.0;  // rad/s per rpm

static ts_model* load(const char* yaml) {
  ts_model* m = NULL;
  char err[512];
  ts_status st = ts_model_load_string(&m, yaml, strlen(yaml), "test.yaml", err, sizeof err);
  if (st != TS_OK) fail_msg("%s", err);
  return m;
}

// feed ts_metrics samples of a 1-joint model with the torque given (the dynamics bypassed): the
// phases k hold (tau_k, qd_k) for dur_k; each change happens within 1e-9 s
typedef struct phase {
  double tau, qd, dur;
} phase;

static void feed(ts_metrics* a, const phase* ph, int np, int per_phase) {
  double t = 0, q = 0, qdd = 0, terms[TS_TERM_COUNT] = {0};
  for (int p = 0; p < np; p++) {
    double t0 = t + (p ? 1e-9 : 0.0), t1 = t + ph[p].dur;
    for (int k = 0; k <= per_phase; k++) {
      double tk = t0 + (t1 - t0) * k / per_phase;
      q += ph[p].qd * (k ? (t1 - t0) / per_phase : 0.0);
      ts_metrics_add(a, tk, &q, &ph[p].qd, &qdd, &ph[p].tau, terms, NULL);
    }
    t = t1;
  }
}

//------------------------------------------------------------------------------------------------
// Gear
//------------------------------------------------------------------------------------------------

static const char* k_gear_joint =
    "joints:\n"
    "  - name: j\n"
    "    type: revolute\n"
    "    dh: {a: 0, alpha: 0, d: 0, theta: 0}\n"
    "    gear: {type: strain_wave, ratio: 100, efficiency: 0.8, rated_torque: 87,\n"
    "           rated_input_speed: \"2000 rpm\", rated_life: 10000, average_torque_limit: 140,\n"
    "           repeated_peak: 204, max_input_speed: \"5600 rpm\",\n"
    "           max_average_input_speed: \"3500 rpm\"}\n";

// a constant torque at a constant speed: T_av is that torque, n_av that speed, and L10 the
// catalogue formula by hand
static void gear_life_constant_cycle(void** state) {
  (void)state;
  ts_model* m = load(k_gear_joint);
  ts_metrics* a = ts_metrics_create(m);
  phase ph = {50.0, 1.0, 2.0};  // 50 N m at 1 rad/s output for 2 s
  feed(a, &ph, 1, 200);
  ts_joint_metrics jm;
  assert_int_equal(ts_metrics_result(a, &jm, NULL), TS_OK);
  assert_close(jm.train.torque_av, 50.0, 1e-12);
  assert_close(jm.train.input_speed_av, 100.0, 1e-12);  // N qd = 100 rad/s
  // L10 = 10000 h (87 / 50)^3 (2000 rpm / 100 rad/s) = 10000 * 5.268024 * 2.0943951 = 110333 h
  double by_hand = 10000.0 * 5.268024 * (2000.0 * RPM / 100.0);
  assert_close(jm.train.life, by_hand, 1e-12);
  assert_close(jm.train.life, 110333.27, 1e-6);
  assert_close(jm.train.flange_peak, 50.0, 1e-12);
  // its check: 50 / 140 of the average-torque limit, the life against a required 100000 h
  ts_budget b;
  memset(&b, 0, sizeof b);
  b.margin = NAN, b.ambient = NAN, b.life = 100000;
  for (int k = 0; k < 3; k++) b.limit[0][k] = NAN;
  ts_joint_check c;
  assert_int_equal(ts_check_limits(m, &b, 0.0, &jm, &c), 1);
  assert_close(c.util[TS_LIMIT_GEAR_AVERAGE], 50.0 / 140.0, 1e-12);
  assert_close(c.util[TS_LIMIT_GEAR_LIFE], 100000.0 / by_hand, 1e-12);
  assert_close(c.util[TS_LIMIT_GEAR_INPUT_SPEED], 100.0 / (5600 * RPM), 1e-12);
  // a required life of 120000 h is more than it has: the verdict names the gear's life
  b.life = 120000;
  assert_int_equal(ts_check_limits(m, &b, 0.0, &jm, &c), 0);
  assert_int_equal(c.pass[TS_LIMIT_GEAR_LIFE], 0);
  assert_int_equal(c.binding, TS_LIMIT_GEAR_LIFE);
  assert_string_equal(ts_limit_name(c.binding), "gear.life");
  ts_metrics_destroy(a);
  ts_model_destroy(m);
}

// the duty cycle of a strain-wave maker's selection example (Honpine, "How to Selection Harmonic
// Reduction Gear?"): (150 N m, 0.2 s, 10 rpm), (82, 3, 20), (130, 0.3, 10), (0, 0.2, 0), whose
// page states T_av = 89 N m; by hand
//   T_av = ((10*0.2*150^3 + 20*3*82^3 + 10*0.3*130^3) / (10*0.2 + 20*3 + 10*0.3))^(1/3)
//        = (46423080 / 65)^(1/3) = 89.39 N m,
// and HD's average speed counts the pause: n_av = 65 rpm s / 3.7 s = 17.568 rpm at the output
static void gear_maker_duty_cycle(void** state) {
  (void)state;
  ts_model* m = load(k_gear_joint);
  ts_metrics* a = ts_metrics_create(m);
  phase ph[4] = {{150, 10 * RPM, 0.2}, {82, 20 * RPM, 3.0}, {130, 10 * RPM, 0.3}, {0, 0, 0.2}};
  feed(a, ph, 4, 400);
  ts_joint_metrics jm;
  assert_int_equal(ts_metrics_result(a, &jm, NULL), TS_OK);
  assert_close(jm.train.torque_av, cbrt(46423080.0 / 65.0), 1e-7);
  assert_close(jm.train.torque_av, 89.39, 1e-4);
  assert_close(jm.train.input_speed_av, 100 * 65.0 / 3.7 * RPM, 1e-7);
  assert_close(jm.train.flange_peak, 150, 1e-12);
  assert_close(jm.train.input_speed_max, 100 * 20 * RPM, 1e-12);
  ts_metrics_destroy(a);
  ts_model_destroy(m);
}

// the cycloidal type's exponent 10/3 (Nabtesco) weights the same cycle differently
static void gear_life_exponent_of_type(void** state) {
  (void)state;
  ts_model* m = load(
      "joints:\n"
      "  - {name: j, type: revolute, dh: {a: 0},\n"
      "     gear: {type: cycloidal, ratio: 81, rated_torque: 412, rated_input_speed: 15,\n"
      "            rated_life: 6000}}\n");
  assert_close(m->joints[0].train.gear.life_exponent, 10.0 / 3.0, 0);
  ts_metrics* a = ts_metrics_create(m);
  phase ph[2] = {{300, 0.2, 1.0}, {100, 0.1, 1.0}};
  feed(a, ph, 2, 100000);
  ts_joint_metrics jm;
  assert_int_equal(ts_metrics_result(a, &jm, NULL), TS_OK);
  // T_m = ((0.2*300^(10/3) + 0.1*100^(10/3)) / 0.3)^(3/10), N_m = 81 * 0.3 / 2 rad/s
  double p = 10.0 / 3.0, Tm = pow((0.2 * pow(300, p) + 0.1 * pow(100, p)) / 0.3, 1 / p);
  assert_close(jm.train.torque_av, Tm, 1e-6);
  double Nm = 81 * 0.3 / 2;
  assert_close(jm.train.life,
               6000 * pow(412 / jm.train.torque_av, p) * (15 / jm.train.input_speed_av), 1e-12);
  assert_close(jm.train.input_speed_av, Nm, 1e-6);
  ts_metrics_destroy(a);
  ts_model_destroy(m);
}

//------------------------------------------------------------------------------------------------
// Motor: stations and the winding
//------------------------------------------------------------------------------------------------

static const char* k_motor_joint =
    "joints:\n"
    "  - name: j\n"
    "    type: revolute\n"
    "    dh: {a: 0}\n"
    "    motor: {torque_constant: 0.1, resistance: 1.0, thermal_resistance: 2.0,\n"
    "            thermal_time_constant: 100, max_winding_temperature: 155, peak_torque: 1,\n"
    "            continuous_torque: 0.5}\n";

// at stall the winding settles at T_amb + P R_th, P rising with R(T):
//   x = P0 / (1/R_th - P1), P0 = R(T_amb) i^2, P1 = R20 alpha i^2
static void winding_at_stall(void** state) {
  (void)state;
  ts_model* m = load(k_motor_joint);
  ts_metrics* a = ts_metrics_create(m);
  ts_metrics_set_ambient(a, 25.0);
  phase ph = {0.2, 0.0, 10.0};  // 0.2 N m held: i = 2 A
  feed(a, &ph, 1, 100);
  ts_joint_metrics jm;
  assert_int_equal(ts_metrics_result(a, &jm, NULL), TS_OK);
  double i2 = 4.0, P0 = 1.0 * (1 + 0.00393 * (25 - 20)) * i2, P1 = 1.0 * 0.00393 * i2;
  double x = P0 / (1 / 2.0 - P1);  // 8.42198 K
  assert_close(jm.train.winding_max, 25 + x, 1e-9);
  assert_close(jm.train.winding_start, 25 + x, 1e-9);
  assert_close(jm.train.current_peak, 2.0, 1e-12);
  assert_close(jm.train.current_rms, 2.0, 1e-12);
  // without the temperature coefficient this would be T_amb + P R_th = 25 + 4 * 2 = 33 C; R(T)
  // adds the rest
  assert_true(jm.train.winding_max > 33.0 && jm.train.winding_max < 33.5);
  // settling from ambient: the rise after c cycles is x (1 - A^c), A = exp(-T / tau_eff),
  // tau_eff = C / (1/R_th - P1), C = tau / R_th
  double tau_eff = (100 / 2.0) / (1 / 2.0 - P1), A = exp(-10.0 / tau_eff);
  assert_close(jm.train.settle_time, ceil(log(0.01) / log(A)) * 10.0, 1e-12);
  // the average copper loss of the settled cycle is what leaves through R_th: x / R_th
  assert_close(jm.train.copper_loss_av, x / 2.0, 1e-9);
  // the check: (T - T_amb) / (T_max - T_amb)
  ts_joint_check c;
  ts_check_limits(m, NULL, 0.0, &jm, &c);
  assert_close(c.util[TS_LIMIT_MOTOR_TEMPERATURE], x / (155 - 25), 1e-9);
  ts_metrics_destroy(a);
  ts_model_destroy(m);
}

// within a cycle the rise from ambient follows x (1 - exp(-t / tau_eff)): steps of any length
// compose to the closed form
static void winding_first_order_rise(void** state) {
  (void)state;
  ts_model* m = load(k_motor_joint);
  const ts_motor* mo = &m->joints[0].train.motor;
  double i2 = 9.0, T_amb = 40.0;
  double P0 = (1 + 0.00393 * (T_amb - 20)) * i2, P1 = 0.00393 * i2, k = 1 / 2.0 - P1;
  double x_inf = P0 / k, tau_eff = (100 / 2.0) / k;
  double x = 0, t = 0;
  srand(7);
  for (int s = 0; s < 1000; s++) {
    double h = 0.5 * rand() / RAND_MAX;
    double A, B;
    assert_int_equal(ts_thermal_step(mo, T_amb, i2, h, &A, &B), 0);
    x = A * x + B;
    t += h;
    if (s % 97 == 0) assert_close(x, x_inf * (1 - exp(-t / tau_eff)), 1e-12);
  }
  assert_close(x, x_inf * (1 - exp(-t / tau_eff)), 1e-12);
  // no current: the rise decays with the winding's own time constant
  double A, B;
  ts_thermal_step(mo, T_amb, 0.0, 30.0, &A, &B);
  assert_close(A, exp(-30.0 / 100.0), 1e-15);
  assert_close(B, 0.0, 0);
  ts_model_destroy(m);
}

// a cycle of i on for t_on, off for t_off, repeated until periodic: the start of the settled
// cycle is x_s = x1 (1 - a1) a0 / (1 - a1 a0) and its hottest point the end of the on phase
static void winding_on_off_periodic(void** state) {
  (void)state;
  ts_model* m = load(k_motor_joint);
  ts_metrics* a = ts_metrics_create(m);
  phase ph[2] = {{0.3, 0.0, 20.0}, {0.0, 0.0, 40.0}};  // 3 A for 20 s, then nothing for 40 s
  feed(a, ph, 2, 2000);
  ts_joint_metrics jm;
  assert_int_equal(ts_metrics_result(a, &jm, NULL), TS_OK);
  double i2 = 9.0, P0 = (1 + 0.00393 * 5) * i2, P1 = 0.00393 * i2, k1 = 0.5 - P1;
  double x1 = P0 / k1, a1 = exp(-20.0 * k1 / 50.0), a0 = exp(-40.0 / 100.0);
  double xs = x1 * (1 - a1) * a0 / (1 - a1 * a0);
  double xon = x1 + (xs - x1) * a1;
  // the change of current within 1e-9 s and the mean i^2 over that step: 1e-7 relative
  assert_close(jm.train.winding_start, 25 + xs, 1e-7);
  assert_close(jm.train.winding_max, 25 + xon, 1e-7);
  ts_metrics_destroy(a);
  ts_model_destroy(m);
}

// the voltage at a known operating point: u = R(T_ref) i + ke w_m, R at the hottest winding the
// motor allows; and the stations' identities
static void voltage_and_stations(void** state) {
  (void)state;
  ts_model* m = load(
      "joints:\n"
      "  - name: j\n"
      "    type: revolute\n"
      "    dh: {a: 0}\n"
      "    friction: {viscous: 2.5}\n"
      "    gear: {type: planetary, ratio: 10, efficiency: 0.9}\n"
      "    motor: {torque_constant: 0.08, back_emf_constant: 0.085, resistance: 0.5,\n"
      "            max_winding_temperature: 120, inductance: 0.001}\n"
      "    drive: {bus_voltage: 24}\n");
  ts_dyn_ws* w = ts_dyn_ws_create(m);
  ts_traj* tr = ts_traj_create(1, 101);
  for (size_t k = 0; k < 101; k++) tr->t[k] = 0.01 * k, tr->qd[k] = 2.0, tr->q[k] = 0.02 * k;
  ts_joint_metrics jm;
  ts_arm_metrics am;
  assert_int_equal(ts_metrics_traj(m, w, TS_METHOD_LE, tr, &jm, &am), TS_OK);
  // tau = 2.5 * 2 = 5 N m driving: tau_m = 5 / (10 * 0.9), i = tau_m / 0.08, w_m = 20 rad/s
  double tm = 5.0 / 9.0, i = tm / 0.08, R = 0.5 * (1 + 0.00393 * (120 - 20));
  double u = R * i + 0.085 * 20;
  assert_close(jm.train.motor_peak, tm, 1e-12);
  assert_close(jm.train.current_peak, i, 1e-12);
  assert_close(jm.train.voltage_peak, u, 1e-12);
  ts_joint_check c;
  ts_check_limits(m, NULL, 0.0, &jm, &c);
  assert_close(c.util[TS_LIMIT_MOTOR_VOLTAGE], u / 24, 1e-12);
  // the bus power of this one joint is u i
  assert_close(am.peak_power, u * i, 1e-12);
  assert_close(am.energy_used, u * i * 1.0, 1e-12);

  // stations at one random sample: flange + N^2 J qdd = tau; the motor torque through the
  // efficiency in the direction of the power; L di/dt in the voltage
  ts_drivetrain dt = m->joints[0].train;
  double N = 10, J = 3e-5, tau = -4.0, qd = 1.5, qdd = 30, didt = 200;
  ts_station s;
  ts_station_eval(&s, &dt, N, J, 1.0, tau, qd, qdd, didt, 20.0);
  assert_close(s.flange + N * N * J * qdd, tau, 1e-15);
  double out = tau - N * N * J * qdd;  // < 0 while qd > 0: the load drives the motor
  assert_close(s.motor_torque, out * 0.9 / N + N * J * qdd, 1e-15);
  assert_close(s.motor_speed, 15.0, 0);
  assert_close(s.voltage, 0.5 * s.current + 0.085 * 15 + 0.001 * didt, 1e-15);
  assert_close(s.copper_loss, 0.5 * s.current * s.current, 1e-15);
  ts_traj_destroy(tr);
  ts_dyn_ws_destroy(w);
  ts_model_destroy(m);
}

//------------------------------------------------------------------------------------------------
// Bearing and reaction wrenches
//------------------------------------------------------------------------------------------------

// a horizontal arm turning about a vertical axis: the bearing carries the tilting moment m g l,
// the weight m g along the axis and the centripetal force m w^2 l across it; at a centre o above
// the joint frame the moment is m l (g - o w^2)
static void bearing_horizontal_arm(void** state) {
  (void)state;
  const double mass = 3.0, l = 0.4, o = 0.05, g = 9.81, w0 = 2.0;
  char yaml[1024];
  snprintf(yaml, sizeof yaml,
           "joints:\n"
           "  - name: j\n"
           "    type: revolute\n"
           "    origin: {xyz: [0, 0, 0]}\n"
           "    link: {mass: %g, com: [%g, 0, 0]}\n"
           "    bearing: {offset: %g, max_tilting_moment: 100, max_axial_load: 1000,\n"
           "              max_radial_load: 1000}\n",
           mass, l, o);
  ts_model* m = load(yaml);
  ts_dyn_ws* ws = ts_dyn_ws_create(m);
  ts_traj* tr = ts_traj_create(1, 11);
  for (size_t k = 0; k < 11; k++) tr->t[k] = 0.1 * k;  // at rest
  ts_joint_metrics jm;
  assert_int_equal(ts_metrics_traj(m, ws, TS_METHOD_RNE, tr, &jm, NULL), TS_OK);
  assert_close(jm.train.tilting_peak, mass * g * l, 1e-12);
  assert_close(jm.train.axial_peak, mass * g, 1e-12);
  assert_close(jm.train.radial_peak, 0.0, 1e-12);
  for (size_t k = 0; k < 11; k++) tr->qd[k] = w0, tr->q[k] = w0 * tr->t[k];
  assert_int_equal(ts_metrics_traj(m, ws, TS_METHOD_RNE, tr, &jm, NULL), TS_OK);
  assert_close(jm.train.tilting_peak, mass * l * (g - o * w0 * w0), 1e-12);
  assert_close(jm.train.radial_peak, mass * w0 * w0 * l, 1e-12);
  ts_joint_check c;
  ts_check_limits(m, NULL, 0.0, &jm, &c);
  assert_close(c.util[TS_LIMIT_BEARING_TILTING], mass * l * (g - o * w0 * w0) / 100, 1e-12);
  ts_traj_destroy(tr);
  ts_dyn_ws_destroy(ws);
  ts_model_destroy(m);
}

static double urand(double lo, double hi) { return lo + (hi - lo) * rand() / (double)RAND_MAX; }

static void cross(double r[3], const double a[3], const double b[3]) {
  r[0] = a[1] * b[2] - a[2] * b[1];
  r[1] = a[2] * b[0] - a[0] * b[2];
  r[2] = a[0] * b[1] - a[1] * b[0];
}

static void mulv(double r[3], const double R[9], const double v[3]) {
  for (int i = 0; i < 3; i++) r[i] = R[3 * i] * v[0] + R[3 * i + 1] * v[1] + R[3 * i + 2] * v[2];
}

// Every link of a random chain in free-body balance, in the base frame with moments about each
// joint's origin o_i: the wrench of joint i on link i, less that of joint i+1, plus gravity,
// equals the rate of change of the link's momentum,
//   F_i - F_(i+1) + m_i g = m_i a_ci
//   N_i - N_(i+1) - (o_(i+1) - o_i) x F_(i+1) + (c_i - o_i) x m_i g
//       = I_i alpha_i + w_i x I_i w_i + (c_i - o_i) x m_i a_ci,
// the kinematics by the classic base-frame recursion (independent of the spatial-vector
// Newton-Euler in joint frames that ts_dyn_wrench uses)
static void wrench_free_body_random_chain(void** state) {
  (void)state;
  srand(11);
  for (int trial = 0; trial < 20; trial++) {
    int n = 2 + trial % 5;
    ts_model* m = ts_model_create(n);
    m->gravity[0] = urand(-3, 3), m->gravity[1] = urand(-3, 3), m->gravity[2] = -9.81;
    for (int i = 0; i < n; i++) {
      ts_joint* j = &m->joints[i];
      snprintf(j->name, sizeof j->name, "j%d", i);
      j->kin = TS_KIN_ORIGIN;
      for (int k = 0; k < 3; k++) {
        j->xyz[k] = urand(-0.4, 0.4), j->rpy[k] = urand(-3, 3), j->axis[k] = urand(-1, 1);
        j->link.com[k] = urand(-0.2, 0.2);
      }
      j->link.mass = urand(0.5, 4);
      // a physical inertia: diagonal, rotated
      double d[3] = {urand(0.01, 0.1), urand(0.01, 0.1), 0};
      d[2] = urand(fabs(d[0] - d[1]) + 1e-3, d[0] + d[1]);
      j->link.inertia[0] = d[0], j->link.inertia[1] = d[1], j->link.inertia[2] = d[2];
      j->link.inertia[3] = j->link.inertia[4] = j->link.inertia[5] = 0;
    }
    assert_int_equal(ts_model_update(m, NULL, 0), TS_OK);
    ts_dyn_ws* ws = ts_dyn_ws_create(m);
    double q[8], qd[8], qdd[8], W[6 * 8];
    for (int i = 0; i < n; i++) q[i] = urand(-3, 3), qd[i] = urand(-2, 2), qdd[i] = urand(-5, 5);
    ts_dyn_wrench(m, ws, W, q, qd, qdd);
    // per link in the base frame: joint origin o, axis z, COM c, rotation of the link frame
    double o[9][3], z[8][3], c[8][3], RL[8][9], w[8][3], al[8][3], ao[8][3], ac[8][3];
    double F[9][3], Nm[9][3];  // joint wrenches in the base frame (moment about o_i)
    for (int i = 0; i < n; i++) {
      double pL[3];
      ts_dyn_link_pose(m, ws, RL[i], pL, i, q);
      // origin kinematics: the joint frame is at the link frame's origin, its axis R_L axis
      double ax[3], nrm = 0;
      for (int k = 0; k < 3; k++) nrm += m->joints[i].axis[k] * m->joints[i].axis[k];
      for (int k = 0; k < 3; k++) ax[k] = m->joints[i].axis[k] / sqrt(nrm);
      mulv(z[i], RL[i], ax);
      memcpy(o[i], pL, sizeof pL);
      double cl[3];
      mulv(cl, RL[i], m->joints[i].link.com);
      for (int k = 0; k < 3; k++) c[i][k] = pL[k] + cl[k];
      // the wrench from F_i's frame to the base: R_F = R_L Y_R'
      const double* Y = m->joints[i].dv.Y_R;
      double RF[9];
      for (int r = 0; r < 3; r++) {
        for (int s = 0; s < 3; s++) {
          RF[3 * r + s] = RL[i][3 * r] * Y[3 * s] + RL[i][3 * r + 1] * Y[3 * s + 1] +
                          RL[i][3 * r + 2] * Y[3 * s + 2];
        }
      }
      mulv(F[i], RF, W + 6 * i);
      mulv(Nm[i], RF, W + 6 * i + 3);
    }
    memset(F[n], 0, sizeof F[n]);
    memset(Nm[n], 0, sizeof Nm[n]);
    memset(o[n], 0, sizeof o[n]);
    // kinematics outward: w_i = w_(i-1) + z_i qd_i, alpha_i = alpha_(i-1) + z_i qdd_i +
    // w_(i-1) x z_i qd_i; a_o(i) = a_o(i-1) + alpha_(i-1) x r + w_(i-1) x (w_(i-1) x r)
    double wp[3] = {0, 0, 0}, alp[3] = {0, 0, 0}, aop[3] = {0, 0, 0}, op[3] = {0, 0, 0};
    for (int i = 0; i < n; i++) {
      double r[3], t1[3], t2[3], t3[3];
      for (int k = 0; k < 3; k++) r[k] = o[i][k] - op[k];
      cross(t1, alp, r);
      cross(t2, wp, r);
      cross(t3, wp, t2);
      double wz[3];
      cross(wz, wp, z[i]);
      for (int k = 0; k < 3; k++) {
        ao[i][k] = aop[k] + t1[k] + t3[k];
        w[i][k] = wp[k] + z[i][k] * qd[i];
        al[i][k] = alp[k] + z[i][k] * qdd[i] + wz[k] * qd[i];
      }
      // the COM: a_c = a_o + alpha x (c - o) + w x (w x (c - o))
      double rc[3], u1[3], u2[3], u3[3];
      for (int k = 0; k < 3; k++) rc[k] = c[i][k] - o[i][k];
      cross(u1, al[i], rc);
      cross(u2, w[i], rc);
      cross(u3, w[i], u2);
      for (int k = 0; k < 3; k++) ac[i][k] = ao[i][k] + u1[k] + u3[k];
      memcpy(wp, w[i], sizeof wp);
      memcpy(alp, al[i], sizeof alp);
      memcpy(aop, ao[i], sizeof aop);
      memcpy(op, o[i], sizeof op);
    }
    for (int i = 0; i < n; i++) {
      const ts_joint* j = &m->joints[i];
      double mass = j->link.mass, *g = m->gravity;
      // the inertia about the COM in the base frame: R_L Ic R_L'
      double Ic[9] = {j->link.inertia[0], 0, 0, 0, j->link.inertia[1], 0, 0, 0, j->link.inertia[2]};
      double I[9] = {0};
      for (int r = 0; r < 3; r++) {
        for (int s = 0; s < 3; s++) {
          for (int a = 0; a < 3; a++) {
            for (int b = 0; b < 3; b++)
              I[3 * r + s] += RL[i][3 * r + a] * Ic[3 * a + b] * RL[i][3 * s + b];
          }
        }
      }
      double scale = 0;
      for (int k = 0; k < 3; k++) scale = fmax(scale, fabs(F[i][k]) + fabs(Nm[i][k]));
      // force balance
      for (int k = 0; k < 3; k++) {
        double lhs = F[i][k] - F[i + 1][k] + mass * g[k];
        assert_close(lhs, mass * ac[i][k], 1e-12 * fmax(1, scale));
      }
      // moment balance about o_i
      double rc[3], r1[3], t[3], mg[3], ma[3], Iw[3], Ia[3], wIw[3], tg[3], ta[3];
      for (int k = 0; k < 3; k++) {
        rc[k] = c[i][k] - o[i][k], r1[k] = o[i + 1][k] - o[i][k];
        mg[k] = mass * g[k], ma[k] = mass * ac[i][k];
      }
      cross(t, r1, F[i + 1]);
      cross(tg, rc, mg);
      cross(ta, rc, ma);
      mulv(Iw, I, w[i]);
      mulv(Ia, I, al[i]);
      cross(wIw, w[i], Iw);
      for (int k = 0; k < 3; k++) {
        double lhs = Nm[i][k] - (i + 1 < n ? Nm[i + 1][k] + t[k] : 0.0) + tg[k];
        assert_close(lhs, Ia[k] + wIw[k] + ta[k], 1e-12 * fmax(1, scale));
      }
      // and the wrench's z moment is the rigid-body torque of the equation of motion
    }
    double tau[8];
    ts_dyn_rne(m, ws, tau, q, qd, qdd);
    for (int i = 0; i < n; i++) assert_close(W[6 * i + 5], tau[i], 1e-12);
    ts_dyn_ws_destroy(ws);
    ts_model_destroy(m);
  }
}

//------------------------------------------------------------------------------------------------
// The bus
//------------------------------------------------------------------------------------------------

// one joint, a motor with (almost) no resistance: the energy the bus delivers is the joint's
// mechanical energy divided by the gear's efficiency, and what it gets back the regenerated
// energy times it; and the bus energy is the integral of u i
static void bus_energy_one_joint(void** state) {
  (void)state;
  ts_model* m = load(
      "gravity: [0, -9.81, 0]\n"
      "joints:\n"
      "  - name: swing\n"
      "    type: revolute\n"
      "    dh: {a: 0.8, theta: \"-90 deg\"}\n"
      "    link: {mass: 1.5, shape: point}\n"
      "    gear: {type: strain_wave, ratio: 50, efficiency: 0.8}\n"
      "    motor: {torque_constant: 0.1, resistance: 1e-12}\n");
  ts_dyn_ws* w = ts_dyn_ws_create(m);
  size_t ns = 2001;
  ts_traj* tr = ts_traj_create(1, ns);
  double tend = 2 * M_PI / 3.0;
  for (size_t k = 0; k < ns; k++) {
    double t = tend * k / (ns - 1);
    tr->t[k] = t, tr->q[k] = 1.2 * sin(3 * t), tr->qd[k] = 3.6 * cos(3 * t);
    tr->qdd[k] = -10.8 * sin(3 * t);
  }
  ts_joint_metrics jm;
  ts_arm_metrics am;
  assert_int_equal(ts_metrics_traj(m, w, TS_METHOD_LE, tr, &jm, &am), TS_OK);
  // the joint's mechanical power tau qd by the closed form tau = m l^2 qdd + m g l sin q, and
  // u i by the stations, integrated by the trapezoid rule
  double in = 0, back = 0, ui_pos = 0, ui_neg = 0, prev[4] = {0};
  for (size_t k = 0; k < ns; k++) {
    double q = tr->q[k], qd = tr->qd[k], qdd = tr->qdd[k];
    double tau = 1.5 * 0.64 * qdd + 1.5 * 9.81 * 0.8 * sin(q), P = tau * qd;
    ts_station s;
    ts_station_eval(&s, &m->joints[0].train, 50, 0, 1.0, tau, qd, qdd, 0, 20);
    double f[4] = {fmax(P, 0) / 0.8, fmin(P, 0) * 0.8, fmax(s.voltage * s.current, 0),
                   fmin(s.voltage * s.current, 0)};
    if (k) {
      double h = tr->t[k] - tr->t[k - 1];
      in += 0.5 * (f[0] + prev[0]) * h, back += 0.5 * (f[1] + prev[1]) * h;
      ui_pos += 0.5 * (f[2] + prev[2]) * h, ui_neg += 0.5 * (f[3] + prev[3]) * h;
    }
    memcpy(prev, f, sizeof f);
  }
  assert_close(am.energy_used, ui_pos, 1e-12);
  assert_close(am.energy_returned, ui_neg, 1e-12);
  assert_close(am.energy_used, in, 1e-9);
  assert_close(am.energy_returned, back, 1e-9);
  assert_true(in > -back);  // the gear's losses both ways
  ts_traj_destroy(tr);
  ts_dyn_ws_destroy(w);
  ts_model_destroy(m);
}

// the braking resistor: 100 W drawn for 1 s, then 50 W regenerated for 1 s; the capacitors
// take E = C (V_max^2 - V^2) / 2 = 0.01 (58^2 - 48^2) / 2 = 5.3 J of it and give it back in the
// next draw, so the resistor burns 50 - 5.3 J every cycle
static void braking_resistor_energy(void** state) {
  (void)state;
  ts_model* m = load(
      "bus: {voltage: 48, capacitance: 0.01, max_voltage: 58}\n"
      "joints:\n"
      "  - {name: j, type: revolute, dh: {a: 0}, drive: {peak_current: 10}}\n");
  ts_metrics* a = ts_metrics_create(m);
  phase ph[2] = {{100, 1.0, 1.0}, {-50, 1.0, 1.0}};
  feed(a, ph, 2, 1000);
  ts_joint_metrics jm;
  ts_arm_metrics am;
  assert_int_equal(ts_metrics_result(a, &jm, &am), TS_OK);
  assert_close(am.bus_absorb, 5.3, 1e-12);
  assert_close(am.braking_energy, 50 - 5.3, 1e-6);
  assert_close(am.braking_peak, 50, 1e-6);
  assert_close(am.regen_peak, 50, 1e-12);
  assert_close(am.energy_used, 100, 1e-6);
  ts_metrics_destroy(a);
  ts_model_destroy(m);
}

//------------------------------------------------------------------------------------------------
// The check on the command line
//------------------------------------------------------------------------------------------------

// a design that passes its lumped limits but overheats its motor, or wears out its gear before
// the required life, fails and says which part and limit
static void cli_check_names_the_part(void** state) {
  (void)state;
  write_file("arm.yaml",
             "joints:\n"
             "  - name: hold\n"
             "    type: revolute\n"
             "    dh: {a: 0}\n"
             "    spring: {stiffness: 100}\n"
             "    actuator: {peak: 100, continuous: 100}\n");
  // held against its spring at 0.5 rad: 50 N m through a 100:1 gear, 0.625 N m at the motor
  write_file("traj.csv", "t,q.hold,qd.hold,qdd.hold\n0,0.5,0,0\n10,0.5,0,0\n");
  write_file("hot.yaml",
             "joints:\n"
             "  hold:\n"
             "    gear: {type: strain_wave, ratio: 100, efficiency: 0.8, rated_torque: 87,\n"
             "           rated_input_speed: \"2000 rpm\", rated_life: 10000}\n"
             "    motor: {torque_constant: 0.05, resistance: 2, thermal_resistance: 3,\n"
             "            thermal_time_constant: 600, max_winding_temperature: 120}\n");
  assert_int_equal(run("%s check arm.yaml traj.csv", TS_CLI), 0);
  assert_int_equal(run("%s check arm.yaml traj.csv --actuators hot.yaml --json c.json", TS_CLI), 1);
  // i = 0.625 / 0.05 = 12.5 A, P = R(T) i^2 ~ 330 W: far beyond 95 K over R_th = 3 K/W
  const char* out = slurp("stdout.txt");
  assert_contains(out, "FAIL: 1 limit exceeded");
  assert_contains(out, "hold.motor.winding_temperature");
  assert_contains(slurp("c.json"), "\"binding\": \"motor.winding_temperature\"");
  // the same motor wound for a low current holds; a required life of 10^9 h does not
  write_file("cool.yaml",
             "joints:\n"
             "  hold:\n"
             "    gear: {type: strain_wave, ratio: 100, efficiency: 0.8, rated_torque: 87,\n"
             "           rated_input_speed: \"2000 rpm\", rated_life: 10000}\n"
             "    motor: {torque_constant: 0.5, resistance: 2, thermal_resistance: 3,\n"
             "            thermal_time_constant: 600, max_winding_temperature: 120}\n");
  assert_int_equal(run("%s check arm.yaml traj.csv --actuators cool.yaml", TS_CLI), 0);
  // at rest the gear does not wear: its life is unlimited and any requirement holds
  write_file("life.yaml", "life: 1e9\n");
  assert_int_equal(
      run("%s check arm.yaml traj.csv --actuators cool.yaml --budget life.yaml", TS_CLI), 0);
  assert_contains(slurp("stdout.txt"), "unlimited");
  // turning, it wears: 50 N m at 1 rad/s out gives 10000 (87/50)^3 (209.44/100) = 110333 h
  write_file("turn.csv", "t,q.hold,qd.hold,qdd.hold\n0,0.5,1,0\n10,10.5,1,0\n");
  write_file("arm2.yaml",
             "joints:\n"
             "  - name: hold\n"
             "    type: revolute\n"
             "    dh: {a: 0}\n"
             "    friction: {viscous: 50}\n");
  assert_int_equal(
      run("%s check arm2.yaml turn.csv --actuators cool.yaml --budget life.yaml", TS_CLI), 1);
  out = slurp("stdout.txt");
  assert_contains(out, "hold.gear.life");
  assert_contains(out, "1.103e+05 h");
  // the JUnit output has a testcase for it
  assert_int_equal(
      run("%s check arm2.yaml turn.csv --actuators cool.yaml --budget life.yaml --junit j.xml",
          TS_CLI),
      1);
  assert_contains(slurp("j.xml"), "name=\"gear.life\"");
}

// the README's drive-train examples: the command prints what the README shows (the README is
// the expected text; the numbers' formulas are tested against closed forms above)
static void readme_drive_train_examples(void** state) {
  (void)state;
  const char* S = TS_SOURCE_DIR;
  assert_int_equal(run("%s check %s/data/ur5e.yaml %s/trajectories/ur5e_pick_place.csv "
                       "--actuators %s/data/ur5e_drives.yaml --margin 0.1 --json c.json",
                       TS_CLI, S, S, S),
                   1);
  const char* out = slurp("stdout.txt");
  assert_prints_readme_block(out,
                             readme_block("torquesize check data/ur5e.yaml "
                                          "trajectories/ur5e_pick_place.csv --actuators "
                                          "data/ur5e_drives.yaml --margin 0.1\n"),
                             5);
  // the verdict is the shoulder's motor, whatever its number
  assert_contains(out,
                  "FAIL: 1 limit exceeded (margin 0.1): "
                  "shoulder_lift_joint.motor.continuous_torque ");
  // without the overlay the lumped arm passes (the README says so)
  assert_int_equal(run("%s check %s/data/ur5e.yaml %s/trajectories/ur5e_pick_place.csv "
                       "--margin 0.1",
                       TS_CLI, S, S),
                   0);
  assert_contains(slurp("stdout.txt"), "PASS: every limit holds with margin 0.1\n");
  // the URDF takes the same overlay and gives the same verdict
  write_file("life.yaml", "life: 20000\nambient: 40\n");
  assert_int_equal(run("%s check %s/data/ur5e.urdf %s/trajectories/ur5e_pick_place.csv "
                       "--actuators %s/data/ur5e_drives.yaml --budget life.yaml",
                       TS_CLI, S, S, S),
                   0);
  assert_contains(slurp("stdout.txt"), "gear.life");
  // torque --terms --wrench: the drive train's columns and the wrench
  assert_int_equal(run("%s torque %s/data/ur5e.yaml %s/trajectories/ur5e_pick_place.csv "
                       "--actuators %s/data/ur5e_drives.yaml --terms --wrench -o ur5e.csv",
                       TS_CLI, S, S, S),
                   0);
  const char* csv = slurp("ur5e.csv");
  assert_contains(csv, ",flange.shoulder_lift_joint,");
  assert_contains(csv, ",current.wrist_1_joint,");
  assert_contains(csv, ",voltage.wrist_3_joint,");
  assert_contains(csv, ",fx.shoulder_pan_joint,fy.shoulder_pan_joint,fz.shoulder_pan_joint,");
  assert_contains(csv, ",mz.wrist_3_joint\n");
  // convert writes the parts back: the written model checks the same
  assert_int_equal(run("%s convert %s/data/ur5e.yaml --actuators %s/data/ur5e_drives.yaml "
                       "-o full.yaml",
                       TS_CLI, S, S),
                   0);
  assert_int_equal(run("%s check full.yaml %s/trajectories/ur5e_pick_place.csv --margin 0.1 "
                       "--json c2.json",
                       TS_CLI, S),
                   1);
  assert_int_equal(run("python3 -c \"import json; a = json.load(open('c.json')); "
                       "b = json.load(open('c2.json')); a.pop('actuators'); "
                       "assert a['joints'] == b['joints'] and a['arm'] == b['arm']\""),
                   0);
  // a gear ratio swept
  assert_int_equal(run("%s sweep %s/data/ur5e.yaml %s/trajectories/ur5e_pick_place.csv "
                       "--actuators %s/data/ur5e_drives.yaml --vary "
                       "shoulder_lift_joint.gear.ratio=80:160:40 -o sw.csv",
                       TS_CLI, S, S, S),
                   0);
  assert_contains(slurp("sw.csv"), "\n120,");
}

// what a first user ran into: a motor without resistance, an ambient in kelvin, rpm written
// as a plain number, a merge key, the printed fastest speed pasted back, and report and sweep
// with the budget's ambient
static void cli_first_user_findings(void** state) {
  (void)state;
  const char* S = TS_SOURCE_DIR;
  write_file("arm.yaml",
             "joints:\n"
             "  - {name: pivot, type: revolute, dh: {a: 0}, friction: {viscous: 2}}\n");
  write_file("move.csv", "t,q.pivot,qd.pivot,qdd.pivot\n0,0,1,0\n1,1,1,0\n");
  // kt but no resistance: the current is known, the voltage is not (no nan column)
  write_file("nor.yaml", "joints:\n  pivot:\n    motor: {torque_constant: 0.5}\n");
  assert_int_equal(run("%s torque arm.yaml move.csv --actuators nor.yaml --terms -o t.csv", TS_CLI),
                   0);
  const char* csv = slurp("t.csv");
  assert_contains(csv, ",current.pivot\n");
  assert_true(strstr(csv, "voltage.") == NULL && strstr(csv, "nan") == NULL);
  assert_int_equal(run("%s check arm.yaml move.csv --actuators nor.yaml", TS_CLI), 0);
  // the bus draws the motor side's power, 2 N m at 1 rad/s for 1 s
  assert_contains(slurp("stdout.txt"), "bus: peak draw 2 W, peak regeneration 0 W, per cycle 2 J");
  // an ambient at or above a winding's limit (313: kelvin typed for Celsius) is an error
  write_file("hot.yaml",
             "joints:\n  pivot:\n    motor: {torque_constant: 0.5, max_winding_temperature: "
             "155}\n");
  write_file("k.yaml", "ambient: 313\n");
  assert_int_equal(run("%s check arm.yaml move.csv --actuators hot.yaml --budget k.yaml", TS_CLI),
                   2);
  assert_contains(slurp("stderr.txt"),
                  "k.yaml:1:10: error: ambient 313 C is not below joint "
                  "'pivot' motor.max_winding_temperature 155 C");
  // a speed as a plain number above 1000 rad/s is most likely rpm: a warning says so
  write_file("rpm.yaml", "joints:\n  pivot:\n    motor: {max_speed: 4000}\n");
  assert_int_equal(run("%s check arm.yaml move.csv --actuators rpm.yaml", TS_CLI), 0);
  assert_contains(slurp("stderr.txt"),
                  "rpm.yaml:3:24: warning: joint 'pivot' motor.max_speed = "
                  "4000 is read in rad/s (38197 rpm)");
  // merge keys are refused with a reason
  write_file("merge.yaml", "joints:\n  pivot:\n    <<: {motor: {torque_constant: 1}}\n");
  assert_int_equal(run("%s check arm.yaml move.csv --actuators merge.yaml", TS_CLI), 2);
  assert_contains(slurp("stderr.txt"),
                  "merge.yaml:3:5: error: merge keys ('<<') are not supported");
  // the printed fastest speed, the dwells kept: the line the README's set-up shows (its demo
  // prints it)
  assert_int_equal(run("%s check %s/data/puma560.yaml %s/trajectories/puma560_pick_place.csv "
                       "--margin 0.1 --find-speed",
                       TS_CLI, S, S),
                   0);
  const char* out = slurp("stdout.txt");
  const char* f = strstr(out, "fastest: the motion ");
  assert_non_null(f);
  double factor = strtod(f + strlen("fastest: the motion "), NULL);
  char shown[128];
  snprintf(shown, sizeof shown, "fastest: the motion %.5g times faster, the dwells kept", factor);
  assert_non_null(readme_block("sh .ci/setup.sh demo"));
  assert_contains(readme_block("sh .ci/setup.sh demo"), shown);
  // the old rule's factor (every sample scaled) passes when pasted back as --speed
  assert_int_equal(run("%s check %s/data/puma560.yaml %s/trajectories/puma560_pick_place.csv "
                       "--margin 0.1 --find-speed-scale-dwells",
                       TS_CLI, S, S),
                   0);
  out = slurp("stdout.txt");
  f = strstr(out, "fastest: --speed ");
  assert_non_null(f);
  factor = strtod(f + strlen("fastest: --speed "), NULL);
  assert_int_equal(run("%s check %s/data/puma560.yaml %s/trajectories/puma560_pick_place.csv "
                       "--margin 0.1 --speed %.5g",
                       TS_CLI, S, S, factor),
                   0);
  // report and sweep take the budget's ambient as check does
  write_file("amb.yaml", "ambient: 75\nmargin: 0.1\n");
  const char* U =
      "%s/data/ur5e.yaml %s/trajectories/ur5e_pick_place.csv --actuators "
      "%s/data/ur5e_drives.yaml --budget amb.yaml";
  char args[1024];
  snprintf(args, sizeof args, U, S, S, S);
  assert_int_equal(run("%s check %s --json c.json", TS_CLI, args), 1);
  assert_int_equal(run("%s report %s -o rep", TS_CLI, args), 1);
  assert_int_equal(run("python3 -c \"import json; a = json.load(open('c.json')); "
                       "b = json.load(open('rep/report.json')); "
                       "assert a['joints'] == b['joints'], 'report differs'; "
                       "assert a['budget']['ambient'] == 75\""),
                   0);
  assert_contains(slurp("rep/report.html"), "a first-order model to an ambient of 75 C");
  assert_int_equal(run("%s sweep %s --vary payload.mass=0:0:1 -o sw.csv", TS_CLI, args), 0);
  assert_contains(slurp("sw.csv"), ",0\n");  // fails as check does
}

// what the review found: a lumped gear next to a motor block keeps its efficiency; a bus on a
// model with lumped actuators only; a bus whose chopper starts below the drives' voltage; the
// JUnit message of a life that falls short; a motor column for a drive train without a gear
static void review_findings(void** state) {
  (void)state;
  ts_model* m = load(
      "bus: {capacitance: 0.01, max_voltage: 58}\n"
      "joints:\n"
      "  - name: j\n"
      "    type: revolute\n"
      "    dh: {a: 0}\n"
      "    friction: {viscous: 4}\n"
      "    actuator: {gear_ratio: 10, efficiency: 0.8}\n"
      "    motor: {torque_constant: 0.1}\n"
      "    drive: {bus_voltage: 48}\n");
  ts_dyn_ws* w = ts_dyn_ws_create(m);
  ts_traj* tr = ts_traj_create(1, 3);
  for (size_t k = 0; k < 3; k++) tr->t[k] = k, tr->qd[k] = 1.0, tr->q[k] = k;
  ts_joint_metrics jm;
  ts_arm_metrics am;
  assert_int_equal(ts_metrics_traj(m, w, TS_METHOD_LE, tr, &jm, &am), TS_OK);
  // 4 N m driving through 10:1 at 0.8
  assert_close(jm.train.motor_peak, 4.0 / (10 * 0.8), 1e-15);
  assert_close(jm.train.current_peak, 4.0 / 8 / 0.1, 1e-15);
  assert_close(am.energy_used, 4.0 / 0.8 * 2, 1e-12);
  ts_traj_destroy(tr);
  ts_dyn_ws_destroy(w);
  ts_model_destroy(m);

  // a bus on a lumped model: regeneration beyond the capacitors goes to the resistor
  m = load(
      "bus: {voltage: 48, capacitance: 0.01, max_voltage: 58}\n"
      "joints:\n  - {name: j, type: revolute, dh: {a: 0}}\n");
  ts_metrics* a = ts_metrics_create(m);
  phase ph[2] = {{100, 1.0, 1.0}, {-50, 1.0, 1.0}};
  feed(a, ph, 2, 1000);
  assert_int_equal(ts_metrics_result(a, &jm, &am), TS_OK);
  assert_close(am.braking_energy, 50 - 5.3, 1e-6);
  ts_metrics_destroy(a);
  ts_model_destroy(m);

  // the chopper below the drives' voltage
  const char* bad =
      "bus: {capacitance: 0.01, max_voltage: 40}\n"
      "joints:\n  - {name: j, type: revolute, dh: {a: 0}, drive: {bus_voltage: 48}}\n";
  char err[512];
  assert_int_equal(ts_model_load_string(&m, bad, strlen(bad), "b.yaml", err, sizeof err),
                   TS_ERR_INPUT);
  assert_string_equal(err,
                      "b.yaml:1:39: error: bus.max_voltage (40) must be above joint 'j' "
                      "drive.bus_voltage (48)");
}

static void review_findings_cli(void** state) {
  (void)state;
  write_file("arm.yaml",
             "joints:\n"
             "  - name: j\n"
             "    type: revolute\n"
             "    dh: {a: 0}\n"
             "    friction: {viscous: 50}\n"
             "    gear: {type: strain_wave, ratio: 100, rated_torque: 87,\n"
             "           rated_input_speed: \"2000 rpm\", rated_life: 10000}\n");
  write_file("turn.csv", "t,q.j,qd.j,qdd.j\n0,0,1,0\n10,10,1,0\n");
  write_file("life.yaml", "life: 200000\n");
  assert_int_equal(run("%s check arm.yaml turn.csv --budget life.yaml --junit j.xml", TS_CLI), 1);
  // 110333 h against 200000 h
  assert_contains(slurp("j.xml"), "j gear.life 110333.");
  assert_contains(slurp("j.xml"), "h falls short of the required 200000 h / 1 (utilisation 181.3%");
  // a motor block alone: the motor column too
  write_file("mo.yaml",
             "joints:\n  - {name: j, type: revolute, dh: {a: 0}, friction: {viscous: 2},\n"
             "     motor: {torque_constant: 0.5, resistance: 1}}\n");
  assert_int_equal(run("%s torque mo.yaml turn.csv --terms -o t.csv", TS_CLI), 0);
  assert_contains(slurp("t.csv"), ",motor.j,flange.j,current.j,voltage.j\n");
  // 2 N m at 1 rad/s, no gear: i = 4 A, u = R(20 C) 4 + 0.5 * 1 = 4.5 V
  assert_contains(slurp("t.csv"), "\n0,2,0,0,0,0,2,0,2,2,4,4.5\n");
}

static const struct CMUnitTest tests[] = {
    cmocka_unit_test(gear_life_constant_cycle),
    cmocka_unit_test(gear_maker_duty_cycle),
    cmocka_unit_test(gear_life_exponent_of_type),
    cmocka_unit_test(winding_at_stall),
    cmocka_unit_test(winding_first_order_rise),
    cmocka_unit_test(winding_on_off_periodic),
    cmocka_unit_test(voltage_and_stations),
    cmocka_unit_test(bearing_horizontal_arm),
    cmocka_unit_test(wrench_free_body_random_chain),
    cmocka_unit_test(bus_energy_one_joint),
    cmocka_unit_test(braking_resistor_energy),
    cmocka_unit_test_setup_teardown(cli_check_names_the_part, setup, teardown),
    cmocka_unit_test_setup_teardown(readme_drive_train_examples, setup, teardown),
    cmocka_unit_test_setup_teardown(cli_first_user_findings, setup, teardown),
    cmocka_unit_test(review_findings),
    cmocka_unit_test_setup_teardown(review_findings_cli, setup, teardown),
};

TS_TEST_MAIN(tests)
