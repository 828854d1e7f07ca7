// torquesize: sizing metrics, accumulated sample by sample.
#include <math.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>

#include "torquesize/sizing.h"

// integrands kept per joint for the trapezoid rule
enum {
  I_TAU2,
  I_MOTOR2,
  I_SPEED,
  I_SPEED_TAU3,
  I_NEG_POWER,
  // the drive train's
  I_IN_SPEED,     // |w_m|
  I_IN_SPEED_TP,  // |w_m| |tau_out|^p
  I_CURRENT2,     // i^2
  I_EPOS,         // max(0, u i)
  I_ENEG,         // min(0, u i)
  I_COUNT
};

typedef struct joint_acc {
  ts_joint_metrics r;        // running maxima (and the times and values that go with them)
  double prev[I_COUNT];      // integrands at the previous sample
  double integral[I_COUNT];  // integrals so far
  double inertia_max;        // max M_ii
  // the drive train
  int train;          // 1 when the joint has one
  int thermal;        // index of its thermal record (0, 1, ...) or -1 without a thermal model
  double i_prev;      // current at the previous sample (A), for L di/dt
  double i2_prev;     // its square
  double th_A, th_B;  // the winding's rise so far as an affine map of the rise at the start
  double T_ref;       // winding temperature for R in the voltage (C)
  double p;           // the gear's life exponent
} joint_acc;

struct ts_metrics {
  const ts_model* m;
  ts_dyn_ws* ws;   // for the reaction wrench (bearings), NULL when no joint has a bearing
  double ambient;  // C
  int n_thermal;   // joints with a thermal model
  int trains;      // joints with a drive train
  size_t samples;
  size_t nonfinite;  // 1 + the index of the first sample with a non-finite t, qd or tau; 0: none
  int nomem;         // the per-sample record could not grow
  double t0, t_prev;
  double arm_prev[2], arm_int[2];  // min(0, P) and max(0, P) of the total power P
  ts_arm_metrics arm;
  // per sample: t, bus power P, then (A, B) of every thermal joint; grown by doubling
  double* rec;
  size_t rec_bytes;   // its size
  size_t rec_cap;     // samples it has room for at rec_stride
  size_t rec_stride;  // doubles per sample
  joint_acc j[];
};

double ts_envelope_torque(const ts_actuator* a, double speed) {
  int n = a->n_envelope;
  if (n == 0) return INFINITY;
  const double(*e)[2] = a->envelope;
  if (speed <= e[0][0]) return e[0][1];
  for (int k = 1; k < n; k++) {
    if (speed <= e[k][0]) {
      double f = (speed - e[k - 1][0]) / (e[k][0] - e[k - 1][0]);
      return e[k - 1][1] + f * (e[k][1] - e[k - 1][1]);
    }
  }
  return 0.0;
}

double ts_envelope_use(const ts_actuator* a, double speed, double torque) {
  double avail = ts_envelope_torque(a, speed);
  if (avail > 0) return torque / avail;
  // no torque is left at this speed: the speed as a share of the speed where the curve gives
  // none (its first zero-torque point past 0, else its end), at least 1 when torque is demanded
  double v_end = a->envelope[a->n_envelope - 1][0];
  for (int k = 0; k < a->n_envelope; k++) {
    if (a->envelope[k][1] <= 0 && a->envelope[k][0] > 0) {
      v_end = a->envelope[k][0];
      break;
    }
  }
  double u = v_end > 0 ? speed / v_end : 1.0;
  return torque > 0 ? fmax(u, 1.0) : u;
}

static int has_thermal(const ts_motor* mo) {
  return mo->given && !isnan(mo->thermal_resistance) && !isnan(mo->thermal_time_constant) &&
         !isnan(mo->resistance) && !isnan(mo->torque_constant);
}

ts_metrics* ts_metrics_create(const ts_model* m) {
  ts_metrics* a = calloc(1, sizeof *a + (size_t)m->n * sizeof(joint_acc));
  if (!a) return NULL;
  a->m = m;
  a->ambient = TS_AMBIENT_DEFAULT;
  int bearings = 0;
  for (int i = 0; i < m->n; i++) bearings |= m->joints[i].train.bearing.given;
  if (bearings && !(a->ws = ts_dyn_ws_create(m))) {
    free(a);
    return NULL;
  }
  ts_metrics_reset(a);
  return a;
}

void ts_metrics_destroy(ts_metrics* a) {
  if (!a) return;
  ts_dyn_ws_destroy(a->ws);
  free(a->rec);
  free(a);
}

void ts_metrics_set_ambient(ts_metrics* a, double ambient) {
  a->ambient = ambient;
  ts_metrics_reset(a);
}

void ts_metrics_reset(ts_metrics* a) {
  const ts_model* m = a->m;
  ts_dyn_ws* ws = a->ws;
  double* rec = a->rec;
  size_t bytes = a->rec_bytes;
  double ambient = a->ambient;
  memset(a, 0, sizeof *a + (size_t)m->n * sizeof(joint_acc));
  a->m = m;
  a->ws = ws;
  a->rec = rec;
  a->rec_bytes = bytes;
  a->ambient = ambient;
  a->arm.peak_power = -INFINITY;
  a->arm.regen_peak = 0;
  for (int i = 0; i < m->n; i++) {
    const ts_joint* jt = &m->joints[i];
    joint_acc* J = &a->j[i];
    ts_joint_metrics* r = &J->r;
    r->peak = r->envelope_util = r->motor_peak = -1;
    J->train = ts_drivetrain_any(&jt->train);
    a->trains += J->train;
    J->thermal = has_thermal(&jt->train.motor) ? a->n_thermal++ : -1;
    J->th_A = 1.0, J->th_B = 0.0;
    double Tw = jt->train.motor.max_winding_temperature;
    J->T_ref = isnan(Tw) ? 20.0 : Tw;
    double p = jt->train.gear.life_exponent;
    J->p = isnan(p) ? ts_gear_default_life_exponent(jt->train.gear.type) : p;
    ts_train_metrics* d = &r->train;
    d->has = J->train;
    d->flange_peak = d->tilting_peak = d->axial_peak = d->radial_peak = -1;
    d->input_speed_max = d->motor_peak = d->current_peak = d->voltage_peak = -1;
  }
  a->rec_stride = 2 + 2 * (size_t)a->n_thermal;
  a->rec_cap = a->rec_bytes / (a->rec_stride * sizeof(double));
}

ts_status ts_metrics_reserve(ts_metrics* a, size_t ns) {
  if (ns <= a->rec_cap || !(a->trains || a->m->bus.given)) return TS_OK;
  double* r = realloc(a->rec, ns * a->rec_stride * sizeof(double));
  if (!r) return TS_ERR_NOMEM;
  a->rec = r;
  a->rec_bytes = ns * a->rec_stride * sizeof(double);
  a->rec_cap = ns;
  return TS_OK;
}

static double sq(double x) { return x * x; }

// room for one more sample in the record; 0, or -1 when it cannot grow
static int rec_reserve(ts_metrics* a) {
  if (a->samples < a->rec_cap) return 0;
  size_t cap = a->rec_cap ? 2 * a->rec_cap : 1024;
  return ts_metrics_reserve(a, cap) == TS_OK ? 0 : -1;
}

// the drive train of joint i at one sample: stations, maxima, integrands (into f), thermal map;
// returns the joint's bus power (u i, or tau_m w_m without a motor model)
static double train_add(ts_metrics* a, int i, double t, double dt, const double* qd,
                        const double* qdd, const double* tau, const double* wrench, double* f,
                        double* rec) {
  const ts_joint* jt = &a->m->joints[i];
  joint_acc* J = &a->j[i];
  ts_train_metrics* d = &J->r.train;
  const ts_drivetrain* tr = &jt->train;
  ts_station st;
  // di/dt by the backward difference (0 at the first sample); the current of this sample needs
  // the stations first, so evaluate them with di/dt = 0 and add L di/dt after
  ts_station_eval(&st, tr, jt->act.gear_ratio, jt->act.rotor_inertia, jt->act.efficiency, tau[i],
                  qd[i], qdd[i], 0.0, J->T_ref);
  double cur = st.current;
  if (tr->motor.given && tr->motor.inductance > 0 && dt > 0 && isfinite(st.voltage)) {
    double didt = (cur - J->i_prev) / dt;
    st.voltage += tr->motor.inductance * didt;
    st.power = st.voltage * cur;
  }
  double af = fabs(st.flange), aw = fabs(st.motor_speed), am = fabs(st.motor_torque);
  if (af > d->flange_peak) d->flange_peak = af, d->flange_peak_time = t;
  if (aw > d->input_speed_max) d->input_speed_max = aw;
  if (am > d->motor_peak) d->motor_peak = am;
  // the bus power: u i where the voltage is known, else the motor side's mechanical power
  double power = st.motor_torque * st.motor_speed;
  if (isfinite(cur) && fabs(cur) > d->current_peak) d->current_peak = fabs(cur);
  if (isfinite(st.voltage)) {
    if (fabs(st.voltage) > d->voltage_peak) {
      d->voltage_peak = fabs(st.voltage);
      d->voltage_peak_time = t;
      d->voltage_speed = aw;
    }
    power = st.power;
  }
  f[I_MOTOR2] = sq(st.motor_torque);
  f[I_IN_SPEED] = aw;
  f[I_IN_SPEED_TP] = aw * (J->p == 3.0 ? af * af * af : pow(af, J->p));
  f[I_CURRENT2] = isfinite(cur) ? cur * cur : 0.0;
  f[I_EPOS] = power > 0 ? power : 0.0;
  f[I_ENEG] = power < 0 ? power : 0.0;
  // the bearing: the reaction wrench moved from the joint frame origin to its centre, c = o e_z:
  // n_c = n - c x f, so n_c = (nx + o fy, ny - o fx, nz)
  if (tr->bearing.given && wrench) {
    const double* w = wrench + 6 * i;
    double o = tr->bearing.offset;
    double mx = w[3] + o * w[1], my = w[4] - o * w[0];
    double tilt = sqrt(mx * mx + my * my), axial = fabs(w[2]);
    double radial = sqrt(w[0] * w[0] + w[1] * w[1]);
    if (jt->type == TS_JOINT_PRISMATIC) {
      // a prismatic joint's bearing (a guide) carries every moment; the axis force is its drive
      tilt = sqrt(mx * mx + my * my + w[5] * w[5]);
      axial = NAN;
    }
    if (tilt > d->tilting_peak) d->tilting_peak = tilt, d->tilting_time = t;
    if (axial > d->axial_peak) d->axial_peak = axial;
    if (radial > d->radial_peak) d->radial_peak = radial;
  }
  // the winding: one exact step over [t_prev, t] with the mean of i^2 at its ends
  if (J->thermal >= 0) {
    if (dt > 0) {
      double ak = 1.0, bk = 0.0;  // (has_thermal() made sure the step has its ratings)
      (void)ts_thermal_step(&tr->motor, a->ambient, 0.5 * (J->i2_prev + f[I_CURRENT2]), dt, &ak,
                            &bk);
      J->th_A *= ak;
      J->th_B = ak * J->th_B + bk;
    }
    rec[2 + 2 * J->thermal] = J->th_A;
    rec[3 + 2 * J->thermal] = J->th_B;
  }
  J->i_prev = isfinite(cur) ? cur : 0.0;
  J->i2_prev = f[I_CURRENT2];
  return power;
}

void ts_metrics_add(ts_metrics* a, double t, const double* q, const double* qd, const double* qdd,
                    const double* tau, const double* terms, const double* M_diag) {
  ts_metrics_add_ext(a, t, q, qd, qdd, tau, terms, M_diag, NULL);
}

void ts_metrics_add_ext(ts_metrics* a, double t, const double* q, const double* qd,
                        const double* qdd, const double* tau, const double* terms,
                        const double* M_diag, const double* ext) {
  const ts_model* m = a->m;
  int n = m->n;
  double dt = a->samples ? t - a->t_prev : 0.0;
  // a non-finite value would leave the maxima silently wrong (NAN compares false): remember it,
  // ts_metrics_result() refuses the lot
  int finite = isfinite(t);
  for (int i = 0; i < n; i++) finite &= isfinite(tau[i]) && isfinite(qd[i]) && isfinite(qdd[i]);
  if (!finite && !a->nonfinite) a->nonfinite = a->samples + 1;
  // the drive trains' per-sample record (thermal maps, bus power)
  double* rec = NULL;
  double wrench[6 * TS_MAX_DOF];
  if (a->trains || m->bus.given) {
    if (rec_reserve(a) != 0) {
      a->nomem = 1;
    } else {
      rec = a->rec + a->samples * a->rec_stride;
      rec[0] = t;
    }
    if (a->ws && a->trains) ts_dyn_wrench_ext(m, a->ws, wrench, q, qd, qdd, ext);
  }
  double scratch[2 + 2 * TS_MAX_DOF];
  if (!rec) rec = scratch;
  double bus = 0;
  for (int i = 0; i < n; i++) {
    const ts_actuator* act = &m->joints[i].act;
    joint_acc* J = &a->j[i];
    ts_joint_metrics* r = &J->r;
    double at = fabs(tau[i]), av = fabs(qd[i]), p = tau[i] * qd[i];
    if (at > r->peak) {
      // peak and the term that dominates it
      r->peak = at;
      r->peak_time = t;
      int best = 0;
      for (int k = 1; k < TS_TERM_COUNT; k++) {
        if (fabs(terms[k * n + i]) > fabs(terms[best * n + i])) best = k;
      }
      r->peak_term = (ts_term)best;
    }
    if (av > r->max_speed) r->max_speed = av;
    if (fabs(p) > r->peak_power) r->peak_power = fabs(p);
    double g = fabs(terms[TS_TERM_GRAVITY * n + i]);
    if (g > r->gravity_peak) r->gravity_peak = g;
    if (act->n_envelope > 0) {
      double u = ts_envelope_use(act, av, at);
      if (u > r->envelope_util) {
        r->envelope_util = u;
        r->envelope_time = t;
        r->envelope_speed = av;
        r->envelope_torque = at;
      }
    }
    if (M_diag && M_diag[i] > J->inertia_max) J->inertia_max = M_diag[i];
    // trapezoid rule: integral += (f_prev + f) / 2 dt
    double f[I_COUNT] = {sq(tau[i]), 0, av, av * at * at * at, p < 0 ? p : 0.0, 0, 0, 0, 0, 0};
    if (J->train) {
      bus += train_add(a, i, t, dt, qd, qdd, tau, a->ws ? wrench : NULL, f, rec);
    } else {
      double motor = ts_dyn_motor_torque(act, tau[i], qd[i], qdd[i]);
      if (fabs(motor) > r->motor_peak) r->motor_peak = fabs(motor);
      f[I_MOTOR2] = sq(motor);
      // the motor side's mechanical power: what the bus supplies without a motor model
      bus += motor * act->gear_ratio * qd[i];
    }
    for (int k = 0; k < I_COUNT; k++) {
      J->integral[k] += 0.5 * (J->prev[k] + f[k]) * dt;
      J->prev[k] = f[k];
    }
  }
  if (bus > a->arm.peak_power) {
    a->arm.peak_power = bus;
    a->arm.peak_power_time = t;
  }
  if (-bus > a->arm.regen_peak) a->arm.regen_peak = -bus;
  rec[1] = bus;
  double fa[2] = {bus < 0 ? bus : 0.0, bus > 0 ? bus : 0.0};
  for (int k = 0; k < 2; k++) {
    a->arm_int[k] += 0.5 * (a->arm_prev[k] + fa[k]) * dt;
    a->arm_prev[k] = fa[k];
  }
  if (a->samples == 0) a->t0 = t;
  a->t_prev = t;
  a->samples++;
}

// the winding of joint J over the cycle repeated until it is periodic: the rise x at the cycle's
// start maps to A x + B at its end, so the periodic start is x* = B / (1 - A); within the cycle
// the rise at sample k is A_k x* + B_k
static void thermal_result(const ts_metrics* a, const joint_acc* J, double T, ts_train_metrics* d) {
  const ts_motor* mo = &a->m->joints[J - a->j].train.motor;
  double A = J->th_A, B = J->th_B;
  if (!(A < 1.0)) {
    // no loss to ambient outgrows the copper loss's rise with temperature: it runs away
    d->winding_max = d->winding_start = INFINITY;
    d->settle_time = INFINITY;
    d->copper_loss_av = INFINITY;
    return;
  }
  double xs = B / (1.0 - A), xmax = xs;
  for (size_t k = 0; k < a->samples; k++) {
    const double* r = a->rec + k * a->rec_stride + 2 + 2 * J->thermal;
    double x = r[0] * xs + r[1];
    if (x > xmax) xmax = x;
  }
  d->winding_start = a->ambient + xs;
  d->winding_max = a->ambient + xmax;
  // from ambient the start of cycle c is x* (1 - A^c): within 1 % after c = ln 0.01 / ln A
  // (A = 0: the cycle is far longer than the winding's time constant, one cycle settles it)
  d->settle_time = !(xs > 0) ? 0.0 : A > 0 ? ceil(log(0.01) / log(A)) * T : T;
  // the periodic cycle's energy balance: the copper loss leaves through R_th on average,
  // (1/T) integral P dt = (1/T) integral x / R_th dt + C (x_end - x_start) / T, the last 0
  double sum = 0;
  for (size_t k = 1; k < a->samples; k++) {
    const double* r0 = a->rec + (k - 1) * a->rec_stride;
    const double* r1 = a->rec + k * a->rec_stride;
    double x0 = r0[2 + 2 * J->thermal] * xs + r0[3 + 2 * J->thermal];
    double x1 = r1[2 + 2 * J->thermal] * xs + r1[3 + 2 * J->thermal];
    sum += 0.5 * (x0 + x1) * (r1[0] - r0[0]);
  }
  d->copper_loss_av = sum / (T * mo->thermal_resistance);
}

// the bus over the cycle repeated until periodic: the capacitors take regenerated energy up to
// E_cap above nominal and give it back first when the arm draws; what is beyond goes to the
// braking resistor
static void braking_result(const ts_metrics* a, ts_arm_metrics* arm) {
  const ts_model* m = a->m;
  double V = m->bus.voltage;
  for (int i = 0; i < m->n && isnan(V); i++) V = m->joints[i].train.drive.bus_voltage;
  arm->bus_absorb = arm->braking_energy = arm->braking_peak = NAN;
  if (!m->bus.given || isnan(V) || isnan(m->bus.capacitance) || isnan(m->bus.max_voltage) ||
      !a->rec) {
    return;
  }
  double cap = 0.5 * m->bus.capacitance * (m->bus.max_voltage * m->bus.max_voltage - V * V);
  arm->bus_absorb = cap;
  double e = 0, dumped = 0, peak = 0;
  for (int pass = 0; pass < 64; pass++) {
    double e_start = e;
    dumped = 0, peak = 0;
    for (size_t k = 1; k < a->samples; k++) {
      const double* r0 = a->rec + (k - 1) * a->rec_stride;
      const double* r1 = a->rec + k * a->rec_stride;
      double h = r1[0] - r0[0];
      double P = 0.5 * (r0[1] + r1[1]);  // mean bus power over the step (W, drawn > 0)
      e -= P * h;
      if (e > cap) {
        dumped += e - cap;
        if ((e - cap) / h > peak) peak = (e - cap) / h;
        e = cap;
      }
      if (e < 0) e = 0;
    }
    if (fabs(e - e_start) <= 1e-9 * (cap + 1e-300)) break;
  }
  arm->braking_energy = dumped;
  arm->braking_peak = peak;
}

ts_status ts_metrics_result(const ts_metrics* a, ts_joint_metrics* joints, ts_arm_metrics* arm) {
  if (a->samples < 2) return TS_ERR_USAGE;
  const ts_model* m = a->m;
  double T = a->t_prev - a->t0;
  // a torque that is not a number, or no duration (times that collapsed, e.g. by a speed
  // factor): no metric would be right
  if (a->nonfinite || !(T > 0)) return TS_ERR_INPUT;
  if (a->nomem) return TS_ERR_NOMEM;
  for (int i = 0; i < m->n; i++) {
    const joint_acc* J = &a->j[i];
    const ts_actuator* act = &m->joints[i].act;
    ts_joint_metrics r = J->r;
    r.rms = sqrt(J->integral[I_TAU2] / T);
    r.mean_speed = J->integral[I_SPEED] / T;
    r.cubic_mean =
        J->integral[I_SPEED] > 0 ? cbrt(J->integral[I_SPEED_TAU3] / J->integral[I_SPEED]) : NAN;
    r.energy_returned = J->integral[I_NEG_POWER];
    if (act->n_envelope == 0) {
      r.envelope_util = r.envelope_time = r.envelope_speed = r.envelope_torque = NAN;
    }
    double rotor = act->gear_ratio * act->gear_ratio * act->rotor_inertia;
    r.inertia_ratio = rotor > 0 && J->inertia_max > 0 ? J->inertia_max / rotor : NAN;
    if (act->has_gear_ratio) {
      r.motor_rms = sqrt(J->integral[I_MOTOR2] / T);
    } else {
      r.motor_peak = r.motor_rms = NAN;
    }
    ts_train_metrics* d = &r.train;
    if (J->train) {
      const ts_drivetrain* tr = &m->joints[i].train;
      double ws = J->integral[I_IN_SPEED];
      d->motor_rms = sqrt(J->integral[I_MOTOR2] / T);
      d->input_speed_av = ws / T;
      // no motion: a gear that only holds has no speed-weighted mean (and does not wear)
      d->torque_av = ws > 0 ? pow(J->integral[I_IN_SPEED_TP] / ws, 1.0 / J->p) : NAN;
      d->life = tr->gear.type != TS_GEAR_NONE
                    ? ts_gear_life(&tr->gear, d->torque_av, d->input_speed_av)
                    : NAN;
      if (tr->gear.type == TS_GEAR_NONE) d->torque_av = d->input_speed_av = NAN;
      int motor = tr->motor.given && !isnan(tr->motor.torque_constant);
      d->current_rms = motor ? sqrt(J->integral[I_CURRENT2] / T) : NAN;
      if (!motor) d->current_peak = d->voltage_peak = d->voltage_peak_time = d->voltage_speed = NAN;
      if (isnan(tr->motor.resistance)) d->voltage_peak = d->voltage_peak_time = NAN;
      d->energy_used = J->integral[I_EPOS];
      d->energy_returned = J->integral[I_ENEG];
      if (!tr->bearing.given) {
        d->tilting_peak = d->axial_peak = d->radial_peak = d->tilting_time = NAN;
      } else if (d->axial_peak < 0) {
        d->axial_peak = NAN;
      }
      if (J->thermal >= 0) {
        thermal_result(a, J, T, d);
      } else {
        d->winding_max = d->winding_start = d->settle_time = d->copper_loss_av = NAN;
      }
      r.motor_peak = d->motor_peak;
      r.motor_rms = d->motor_rms;
    } else {
      double* x = &d->flange_peak;
      // every double of the struct after `has` is NAN
      size_t nd = (sizeof *d - offsetof(ts_train_metrics, flange_peak)) / sizeof(double);
      for (size_t k = 0; k < nd; k++) x[k] = NAN;
    }
    joints[i] = r;
  }
  if (arm) {
    *arm = a->arm;
    arm->samples = a->samples;
    arm->duration = T;
    arm->energy_returned = a->arm_int[0];
    arm->energy_used = a->arm_int[1];
    braking_result(a, arm);
  }
  return TS_OK;
}

ts_status ts_metrics_traj(const ts_model* m, ts_dyn_ws* w, ts_method method, const ts_traj* tr,
                          ts_joint_metrics* joints, ts_arm_metrics* arm) {
  return ts_metrics_traj_at(m, w, method, tr, TS_AMBIENT_DEFAULT, joints, arm);
}

ts_status ts_metrics_traj_at(const ts_model* m, ts_dyn_ws* w, ts_method method, const ts_traj* tr,
                             double ambient, ts_joint_metrics* joints, ts_arm_metrics* arm) {
  if (tr->ndof != m->n || tr->ns < 2) return TS_ERR_USAGE;
  ts_metrics* a = ts_metrics_create(m);
  if (!a) return TS_ERR_NOMEM;
  ts_metrics_set_ambient(a, ambient);
  if (ts_metrics_reserve(a, tr->ns) != TS_OK) {
    ts_metrics_destroy(a);
    return TS_ERR_NOMEM;
  }
  size_t n = (size_t)m->n;
  double tau[TS_MAX_DOF], terms[TS_TERM_COUNT * TS_MAX_DOF], Md[TS_MAX_DOF];
  for (size_t k = 0; k < tr->ns; k++) {
    const double *q = tr->q + k * n, *qd = tr->qd + k * n, *qdd = tr->qdd + k * n;
    ts_dyn_inverse_ext(m, w, method, tau, terms, q, qd, qdd,
                       tr->wrench ? tr->wrench + 6 * k : NULL);
    ts_dyn_mass_diag(m, w, Md, q);
    ts_metrics_add_ext(a, tr->t[k], q, qd, qdd, tau, terms, Md,
                       tr->wrench ? tr->wrench + 6 * k : NULL);
  }
  ts_status st = ts_metrics_result(a, joints, arm);
  ts_metrics_destroy(a);
  return st;
}

//------------------------------------------------------------------------------------------------
// Limits and the check
//------------------------------------------------------------------------------------------------

const char* ts_limit_name(ts_limit l) {
  static const char* names[TS_LIMIT_COUNT] = {"peak",
                                              "continuous",
                                              "max_speed",
                                              "envelope",
                                              "gear.repeated_peak",
                                              "gear.average_torque",
                                              "gear.max_input_speed",
                                              "gear.average_input_speed",
                                              "gear.life",
                                              "bearing.tilting_moment",
                                              "bearing.axial_load",
                                              "bearing.radial_load",
                                              "motor.peak_torque",
                                              "motor.continuous_torque",
                                              "motor.max_speed",
                                              "motor.voltage",
                                              "motor.winding_temperature",
                                              "drive.peak_current",
                                              "drive.continuous_current"};
  return (l >= 0 && l < TS_LIMIT_COUNT) ? names[l] : NULL;
}

const char* ts_limit_unit(ts_limit l, ts_joint_type t) {
  int pr = t == TS_JOINT_PRISMATIC;
  switch (l) {
    case TS_LIMIT_SPEED: return pr ? "m/s" : "rad/s";
    case TS_LIMIT_ENVELOPE: return "";
    case TS_LIMIT_GEAR_INPUT_SPEED:
    case TS_LIMIT_GEAR_AVERAGE_SPEED:
    case TS_LIMIT_MOTOR_SPEED: return "rad/s";
    case TS_LIMIT_GEAR_LIFE: return "h";
    case TS_LIMIT_BEARING_TILTING:
    case TS_LIMIT_MOTOR_PEAK:
    case TS_LIMIT_MOTOR_CONTINUOUS: return "N*m";
    case TS_LIMIT_BEARING_AXIAL:
    case TS_LIMIT_BEARING_RADIAL: return "N";
    case TS_LIMIT_MOTOR_VOLTAGE: return "V";
    case TS_LIMIT_MOTOR_TEMPERATURE: return "C";
    case TS_LIMIT_DRIVE_PEAK:
    case TS_LIMIT_DRIVE_CONTINUOUS: return "A";
    default: return ts_joint_effort_unit(t);
  }
}

int ts_limit_applies(const ts_joint* j, ts_limit l) {
  const ts_drivetrain* t = &j->train;
  if (l < TS_LIMIT_LUMPED) return 1;
  if (l <= TS_LIMIT_GEAR_LIFE) return t->gear.type != TS_GEAR_NONE;
  if (l <= TS_LIMIT_BEARING_RADIAL) return t->bearing.given;
  if (l <= TS_LIMIT_MOTOR_TEMPERATURE) return t->motor.given;
  if (l < TS_LIMIT_COUNT) return t->drive.given;
  return 0;
}

double ts_limit_rating(const ts_model* m, int i, const ts_budget* b, ts_limit l) {
  const ts_joint* j = &m->joints[i];
  const ts_drivetrain* t = &j->train;
  double V = isnan(t->drive.bus_voltage) ? m->bus.voltage : t->drive.bus_voltage;
  switch (l) {
    case TS_LIMIT_PEAK:
    case TS_LIMIT_CONTINUOUS:
    case TS_LIMIT_SPEED: {
      double bl = b ? b->limit[i][l] : NAN;
      double ml = l == TS_LIMIT_PEAK         ? j->act.peak
                  : l == TS_LIMIT_CONTINUOUS ? j->act.continuous
                                             : j->act.max_speed;
      return isnan(bl) ? ml : bl;
    }
    case TS_LIMIT_ENVELOPE: return j->act.n_envelope > 0 ? 1.0 : NAN;
    case TS_LIMIT_GEAR_PEAK: return t->gear.repeated_peak;
    case TS_LIMIT_GEAR_AVERAGE: return t->gear.average_torque_limit;
    case TS_LIMIT_GEAR_INPUT_SPEED: return t->gear.max_input_speed;
    case TS_LIMIT_GEAR_AVERAGE_SPEED: return t->gear.max_average_input_speed;
    case TS_LIMIT_GEAR_LIFE:
      // the life is checked where the budget asks for one and the gear has rated data
      return (b && !isnan(t->gear.rated_life) && !isnan(t->gear.rated_torque) &&
              !isnan(t->gear.rated_input_speed))
                 ? b->life
                 : NAN;
    case TS_LIMIT_BEARING_TILTING: return t->bearing.max_tilting_moment;
    case TS_LIMIT_BEARING_AXIAL: return t->bearing.max_axial_load;
    case TS_LIMIT_BEARING_RADIAL: return t->bearing.max_radial_load;
    case TS_LIMIT_MOTOR_PEAK: return t->motor.peak_torque;
    case TS_LIMIT_MOTOR_CONTINUOUS: return t->motor.continuous_torque;
    case TS_LIMIT_MOTOR_SPEED: return t->motor.max_speed;
    case TS_LIMIT_MOTOR_VOLTAGE:
      return isnan(t->motor.torque_constant) || isnan(t->motor.resistance) ? NAN : V;
    case TS_LIMIT_MOTOR_TEMPERATURE:
      return isnan(t->motor.thermal_resistance) || isnan(t->motor.thermal_time_constant) ||
                     isnan(t->motor.resistance) || isnan(t->motor.torque_constant)
                 ? NAN
                 : t->motor.max_winding_temperature;
    case TS_LIMIT_DRIVE_PEAK: return isnan(t->motor.torque_constant) ? NAN : t->drive.peak_current;
    case TS_LIMIT_DRIVE_CONTINUOUS:
      return isnan(t->motor.torque_constant) ? NAN : t->drive.continuous_current;
    default: return NAN;
  }
}

double ts_budget_ambient(const ts_budget* b) {
  return b && !isnan(b->ambient) ? b->ambient : TS_AMBIENT_DEFAULT;
}

// the drive train's values and limits of joint j into c (NAN where unknown)
static void train_limits(const ts_model* m, const ts_joint* j, const ts_budget* budget,
                         const ts_joint_metrics* jm, ts_joint_check* c) {
  const ts_drivetrain* t = &j->train;
  const ts_train_metrics* d = &jm->train;
  for (int k = TS_LIMIT_LUMPED; k < TS_LIMIT_COUNT; k++) c->value[k] = c->limit[k] = NAN;
  if (!d->has) return;
  const ts_gear* g = &t->gear;
  if (g->type != TS_GEAR_NONE) {
    c->value[TS_LIMIT_GEAR_PEAK] = d->flange_peak;
    c->limit[TS_LIMIT_GEAR_PEAK] = g->repeated_peak;
    c->value[TS_LIMIT_GEAR_AVERAGE] = d->torque_av;
    c->limit[TS_LIMIT_GEAR_AVERAGE] = g->average_torque_limit;
    c->value[TS_LIMIT_GEAR_INPUT_SPEED] = d->input_speed_max;
    c->limit[TS_LIMIT_GEAR_INPUT_SPEED] = g->max_input_speed;
    c->value[TS_LIMIT_GEAR_AVERAGE_SPEED] = d->input_speed_av;
    c->limit[TS_LIMIT_GEAR_AVERAGE_SPEED] = g->max_average_input_speed;
    c->value[TS_LIMIT_GEAR_LIFE] = d->life;
    c->limit[TS_LIMIT_GEAR_LIFE] = budget ? budget->life : NAN;
  }
  if (t->bearing.given) {
    c->value[TS_LIMIT_BEARING_TILTING] = d->tilting_peak;
    c->limit[TS_LIMIT_BEARING_TILTING] = t->bearing.max_tilting_moment;
    c->value[TS_LIMIT_BEARING_AXIAL] = d->axial_peak;
    c->limit[TS_LIMIT_BEARING_AXIAL] = t->bearing.max_axial_load;
    c->value[TS_LIMIT_BEARING_RADIAL] = d->radial_peak;
    c->limit[TS_LIMIT_BEARING_RADIAL] = t->bearing.max_radial_load;
  }
  if (t->motor.given) {
    const ts_motor* mo = &t->motor;
    c->value[TS_LIMIT_MOTOR_PEAK] = d->motor_peak;
    c->limit[TS_LIMIT_MOTOR_PEAK] = mo->peak_torque;
    c->value[TS_LIMIT_MOTOR_CONTINUOUS] = d->motor_rms;
    c->limit[TS_LIMIT_MOTOR_CONTINUOUS] = mo->continuous_torque;
    c->value[TS_LIMIT_MOTOR_SPEED] = d->input_speed_max;
    c->limit[TS_LIMIT_MOTOR_SPEED] = mo->max_speed;
    double V = t->drive.bus_voltage;
    if (isnan(V)) V = m->bus.voltage;
    c->value[TS_LIMIT_MOTOR_VOLTAGE] = d->voltage_peak;
    c->limit[TS_LIMIT_MOTOR_VOLTAGE] = V;
    c->value[TS_LIMIT_MOTOR_TEMPERATURE] = d->winding_max;
    c->limit[TS_LIMIT_MOTOR_TEMPERATURE] = mo->max_winding_temperature;
  }
  if (t->drive.given) {
    c->value[TS_LIMIT_DRIVE_PEAK] = d->current_peak;
    c->limit[TS_LIMIT_DRIVE_PEAK] = t->drive.peak_current;
    c->value[TS_LIMIT_DRIVE_CONTINUOUS] = d->current_rms;
    c->limit[TS_LIMIT_DRIVE_CONTINUOUS] = t->drive.continuous_current;
  }
  // a value that cannot be computed (no motor constants for the current) is not checked
  for (int k = TS_LIMIT_LUMPED; k < TS_LIMIT_COUNT; k++) {
    if (isnan(c->value[k])) c->limit[k] = NAN;
  }
}

int ts_check_limits(const ts_model* m, const ts_budget* budget, double margin,
                    const ts_joint_metrics* jm, ts_joint_check* out) {
  int all = 1;
  double ambient = ts_budget_ambient(budget);
  for (int i = 0; i < m->n; i++) {
    const ts_actuator* a = &m->joints[i].act;
    ts_joint_check* c = &out[i];
    double model_limit[3] = {a->peak, a->continuous, a->max_speed};
    c->value[TS_LIMIT_PEAK] = jm[i].peak;
    c->value[TS_LIMIT_CONTINUOUS] = jm[i].rms;
    c->value[TS_LIMIT_SPEED] = jm[i].max_speed;
    c->value[TS_LIMIT_ENVELOPE] = jm[i].envelope_util;
    for (int k = 0; k < 3; k++) {
      double b = budget ? budget->limit[i][k] : NAN;
      c->limit[k] = isnan(b) ? model_limit[k] : b;
    }
    c->limit[TS_LIMIT_ENVELOPE] = a->n_envelope > 0 ? 1.0 : NAN;
    train_limits(m, &m->joints[i], budget, &jm[i], c);
    c->ok = 1;
    c->max_util = 0;
    c->binding = TS_LIMIT_COUNT;
    for (int k = 0; k < TS_LIMIT_COUNT; k++) {
      if (isnan(c->limit[k])) {
        c->util[k] = NAN;
        c->pass[k] = 1;
        continue;
      }
      if (k < TS_LIMIT_LUMPED) {
        c->util[k] = c->value[k] / c->limit[k];
        c->pass[k] = c->value[k] <= (1.0 - margin) * c->limit[k];
      } else {
        if (k == TS_LIMIT_GEAR_LIFE) {
          // the life must reach the required hours: the share of the life they use
          c->util[k] = c->limit[k] / c->value[k];
        } else if (k == TS_LIMIT_MOTOR_TEMPERATURE) {
          // the share of the allowed rise above ambient
          double allowed = c->limit[k] - ambient;
          c->util[k] = allowed > 0 ? (c->value[k] - ambient) / allowed : INFINITY;
        } else {
          c->util[k] = c->value[k] / c->limit[k];
        }
        c->pass[k] = c->util[k] <= 1.0 - margin;
      }
      c->ok &= c->pass[k];
      if (c->util[k] > c->max_util || c->binding == TS_LIMIT_COUNT) {
        c->max_util = c->util[k];
        c->binding = (ts_limit)k;
      }
    }
    all &= c->ok;
  }
  return all;
}

//------------------------------------------------------------------------------------------------
// The fastest the trajectory can run
//------------------------------------------------------------------------------------------------

// does the trajectory pass at speed factor S? (copy: the scaled samples; jm, jc: per joint)
static int passes_at(const ts_model* m, ts_dyn_ws* w, ts_method method, const ts_traj* tr,
                     ts_traj* copy, const ts_budget* b, double margin, ts_speed_rule rule, double S,
                     ts_joint_metrics* jm, ts_joint_check* jc) {
  if (rule == TS_SPEED_KEEP_DWELLS) {
    ts_traj_copy_keep_dwells(copy, tr, S);
  } else {
    ts_traj_copy_scaled(copy, tr, S);
  }
  if (ts_metrics_traj_at(m, w, method, copy, ts_budget_ambient(b), jm, NULL) != TS_OK) return 0;
  return ts_check_limits(m, b, margin, jm, jc);
}

const char* ts_speed_rule_name(ts_speed_rule r) {
  switch (r) {
    case TS_SPEED_KEEP_DWELLS: return "keep_dwells";
    case TS_SPEED_SCALE_ALL: return "scale_all";
    default: return "?";
  }
}

ts_status ts_find_speed(const ts_model* m, ts_dyn_ws* w, ts_method method, const ts_traj* tr,
                        const ts_budget* budget, double margin, double* S, int* joint,
                        ts_limit* limit) {
  return ts_find_speed_rule(m, w, method, tr, budget, margin, TS_SPEED_SCALE_ALL, S, joint, limit,
                            NULL);
}

ts_status ts_find_speed_rule(const ts_model* m, ts_dyn_ws* w, ts_method method, const ts_traj* tr,
                             const ts_budget* budget, double margin, ts_speed_rule rule, double* S,
                             int* joint, ts_limit* limit, double* cycle) {
  if (tr->ndof != m->n || tr->ns < 2 || (unsigned)rule >= TS_SPEED_RULE_COUNT) {
    return TS_ERR_USAGE;
  }
  ts_traj* copy = ts_traj_create(tr->ndof, tr->ns);
  ts_joint_metrics* jm = calloc((size_t)m->n, sizeof *jm);
  ts_joint_check* jc = calloc((size_t)m->n, sizeof *jc);
  ts_status st = TS_OK;
  if (copy && tr->wrench && ts_traj_alloc_wrench(copy) != TS_OK) st = TS_ERR_NOMEM;
  if (!copy || !jm || !jc || st != TS_OK) {
    st = TS_ERR_NOMEM;
    goto done;
  }
  // bracket: lo passes, hi fails
  double lo, hi;
  if (passes_at(m, w, method, tr, copy, budget, margin, rule, 1.0, jm, jc)) {
    lo = 1.0, hi = 2.0;
    while (passes_at(m, w, method, tr, copy, budget, margin, rule, hi, jm, jc)) {
      lo = hi, hi *= 2;
      if (hi > 1073741824.0) {
        st = TS_ERR_INPUT;  // nothing binds
        goto done;
      }
    }
  } else {
    hi = 1.0, lo = 0.5;
    while (!passes_at(m, w, method, tr, copy, budget, margin, rule, lo, jm, jc)) {
      hi = lo, lo /= 2;
      if (lo < 1.0 / 1073741824.0) {
        st = TS_ERR_INPUT;  // a limit fails however slow (gravity alone, say)
        goto done;
      }
    }
  }
  while ((hi - lo) > 1e-4 * lo) {
    double mid = 0.5 * (lo + hi);
    if (passes_at(m, w, method, tr, copy, budget, margin, rule, mid, jm, jc)) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  // what binds: the largest utilisation at the fastest passing factor
  passes_at(m, w, method, tr, copy, budget, margin, rule, lo, jm, jc);
  *S = lo;
  if (cycle) *cycle = copy->t[copy->ns - 1] - copy->t[0];
  *joint = 0;
  *limit = jc[0].binding;
  for (int i = 1; i < m->n; i++) {
    if (jc[i].binding < TS_LIMIT_COUNT &&
        (*limit == TS_LIMIT_COUNT || jc[i].max_util > jc[*joint].max_util)) {
      *joint = i, *limit = jc[i].binding;
    }
  }
done:
  ts_traj_destroy(copy);
  free(jm);
  free(jc);
  return st;
}

int ts_check_limit_count(const ts_joint_check* c, int n) {
  int k = 0;
  for (int i = 0; i < n; i++) {
    for (int l = 0; l < TS_LIMIT_COUNT; l++) k += !isnan(c[i].limit[l]);
  }
  return k;
}
