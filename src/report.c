// torquesize: the actuator selection report (HTML with inline SVG plots, Markdown, JSON).
#define _XOPEN_SOURCE 700
#include <dirent.h>
#include <errno.h>
#include <math.h>
#include <stdint.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "plot.h"
#include "text_util.h"
#include "torquesize/report.h"

#define PATH_MAX_LEN 4096

typedef struct rep {
  const ts_report_input* in;
  const ts_check_result* r;
  const ts_model* m;
  char stage[PATH_MAX_LEN];  // the staging folder inside dir
  int plot_count;
  double* buf;  // scratch: ns doubles per series
  char* err;
  size_t err_sz;
  const char* dir;
} rep;

static ts_status fail(rep* R, ts_status st, const char* fmt, ...) {
  if (R->err && R->err_sz) {
    char msg[512];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    snprintf(R->err, R->err_sz, "%s: error: %s", R->dir, msg);
  }
  return st;
}

static const char* effort_symbol(const ts_joint* j) {
  return j->type == TS_JOINT_PRISMATIC ? "F (N)" : "τ (N m)";
}

// one sentence on the links made as tubes and the bodies mounted on links, or 0 when there are
// none: "Links: shoulder: aluminium tube 80 x 4 mm (2.579 kg, E I = 47.64 kN m²); ..."
static int link_geometry(char* out, size_t sz, const ts_model* m) {
  size_t n = 0;
  int any = 0;
  out[0] = 0;
  for (int i = 0; i < m->n && n < sz; i++) {
    const ts_joint* j = &m->joints[i];
    if (j->shape != TS_SHAPE_TUBE && j->n_add == 0) continue;
    n += (size_t)snprintf(out + n, sz - n, "%s%s:", any ? "; " : "Links: ", j->name);
    any = 1;
    if (j->shape == TS_SHAPE_TUBE && n < sz) {
      const ts_tube* t = &j->tube;
      n += (size_t)snprintf(out + n, sz - n, " %s tube %.4g x %.4g mm (%.4g kg, E I = %.4g kN m²)",
                            t->material == TS_MAT_CUSTOM ? "custom" : ts_material_name(t->material),
                            1e3 * t->outer_diameter, 1e3 * t->wall, j->dv.tube_mass,
                            1e-3 * j->dv.bending);
    }
    if (j->n_add > 0 && n < sz) {
      double ma = 0;
      for (int k = 0; k < j->n_add; k++) ma += j->add[k].mass;
      n += (size_t)snprintf(out + n, sz - n, "%s%d mounted bod%s of %.4g kg",
                            j->shape == TS_SHAPE_TUBE ? ", with " : " ", j->n_add,
                            j->n_add == 1 ? "y" : "ies", ma);
    }
  }
  if (any && n < sz) snprintf(out + n, sz - n, ".");
  return any;
}

static const char* effort_unit(const ts_joint* j) {
  return j->type == TS_JOINT_PRISMATIC ? "N" : "N m";
}

static void html_text(FILE* f, const char* s) { ts_xml_text(f, s); }

// "12.3 N m", "n/a"; rounding noise (|v| < 1e-9) shows as 0
static const char* q(char* b, size_t sz, double v, const char* unit) {
  if (!isfinite(v)) {
    snprintf(b, sz, "n/a");
  } else {
    snprintf(b, sz, "%.4g%s%s", fabs(v) < 1e-9 ? 0.0 : v, unit[0] ? "&nbsp;" : "", unit);
  }
  return b;
}

static const char* speed_unit(const ts_joint* j) {
  return j->type == TS_JOINT_PRISMATIC ? "m/s" : "rad/s";
}

//------------------------------------------------------------------------------------------------
// Plots: drawn into the staging folder, then copied into the page
//------------------------------------------------------------------------------------------------

// copy an SVG file into the page, from its <svg element on. Every PLplot SVG uses the same
// element ids (id="text-clipping0", ...), and ids are global to an HTML page, so each plot's ids
// and references to them (url(#...), href="#...") get the prefix "p<tag>-".
static void inline_svg(FILE* out, const char* path, int tag) {
  FILE* f = fopen(path, "rb");
  if (!f) return;
  fseek(f, 0, SEEK_END);
  long len = ftell(f);
  fseek(f, 0, SEEK_SET);
  char* text = len > 0 ? malloc((size_t)len + 1) : NULL;
  size_t got = text ? fread(text, 1, (size_t)len, f) : 0;
  fclose(f);
  if (!text) return;
  text[got] = 0;
  const char* s = strstr(text, "<svg");
  static const char* refs[] = {"id=\"", "url(#", "href=\"#"};
  while (s && *s) {
    // the nearest reference
    const char* next = NULL;
    int which = -1;
    for (int k = 0; k < 3; k++) {
      const char* hit = strstr(s, refs[k]);
      if (hit && (!next || hit < next)) next = hit, which = k;
    }
    if (!next) {
      fputs(s, out);
      break;
    }
    size_t rl = strlen(refs[which]);
    fwrite(s, 1, (size_t)(next - s) + rl, out);
    fprintf(out, "p%d-", tag);
    s = next + rl;
  }
  free(text);
}

// the next plot file name in the staging folder
static void plot_path(rep* R, char* path, size_t sz) {
  snprintf(path, sz, "%s/plot%d.svg", R->stage, R->plot_count++);
}

// utilisation of every joint at its binding limit
static ts_status plot_overview(rep* R, FILE* html) {
  const ts_model* m = R->m;
  const char* labels[TS_MAX_DOF];
  char text[TS_MAX_DOF][TS_NAME_MAX + 32];
  double values[TS_MAX_DOF];
  for (int i = 0; i < m->n; i++) {
    const ts_joint_check* c = &R->r->check[i];
    snprintf(text[i], sizeof text[i], "%s (%s)", m->joints[i].name,
             c->binding < TS_LIMIT_COUNT ? ts_limit_name(c->binding) : "no limit");
    labels[i] = text[i];
    values[i] = c->binding < TS_LIMIT_COUNT ? c->max_util : NAN;
  }
  char path[PATH_MAX_LEN];
  int tag = R->plot_count;
  plot_path(R, path, sizeof path);
  int h = 120 + 44 * m->n;
  ts_status st = ts_plot_bars(path, "Largest utilisation per joint", NULL, labels, values, m->n,
                              R->r->margin, 860, h < 240 ? 240 : h);
  if (st != TS_OK) return fail(R, st, "cannot draw the utilisation plot");
  inline_svg(html, path, tag);
  return TS_OK;
}

// the motor of joint i on its torque-speed diagram: operating points (|w_m| rpm, |tau_m|), the
// continuous torque to the maximum speed, the peak torque, the line the bus voltage allows
// (tau = kt (V - ke w) / R at the hottest winding), the RMS and peak points; then its winding
// over the cycle repeated from a cold start until it is periodic
static ts_status plot_motor(rep* R, FILE* html, int i) {
  const ts_model* m = R->m;
  const ts_traj* tr = R->in->traj;
  const ts_joint* j = &m->joints[i];
  const ts_motor* mo = &j->train.motor;
  const ts_joint_metrics* jm = &R->r->joint[i];
  size_t ns = tr->ns, n = (size_t)m->n;
  double* sp = R->buf;
  double* tq = R->buf + ns;
  double* cur = R->buf + 2 * ns;
  const double rpm = 60.0 / (2.0 * 3.14159265358979323846);
  double Tref = isnan(mo->max_winding_temperature) ? 20.0 : mo->max_winding_temperature;
  double speed_peak = 0, torque_peak = 0, sum_w2 = 0, dur = tr->t[ns - 1] - tr->t[0];
  for (size_t k = 0; k < ns; k++) {
    ts_station st;
    ts_station_eval(&st, &j->train, j->act.gear_ratio, j->act.rotor_inertia, j->act.efficiency,
                    R->in->tau[k * n + (size_t)i], tr->qd[k * n + (size_t)i],
                    tr->qdd[k * n + (size_t)i], 0.0, Tref);
    sp[k] = fabs(st.motor_speed) * rpm;
    tq[k] = fabs(st.motor_torque);
    cur[k] = st.current;
    if (tq[k] > torque_peak) torque_peak = tq[k], speed_peak = sp[k];
    if (k) sum_w2 += 0.5 * (sp[k] * sp[k] + sp[k - 1] * sp[k - 1]) * (tr->t[k] - tr->t[k - 1]);
  }
  // the voltage line, from no speed to where it reaches no torque (or the max speed)
  double V = j->train.drive.bus_voltage;
  if (isnan(V)) V = m->bus.voltage;
  double env[32][2];
  int nenv = 0;
  double ke = isnan(mo->back_emf_constant) ? mo->torque_constant : mo->back_emf_constant;
  if (!isnan(V) && !isnan(mo->torque_constant) && !isnan(mo->resistance)) {
    double Rh = ts_motor_resistance(mo, Tref), w0 = V / ke;  // no-load speed (rad/s)
    double cap = isnan(mo->peak_torque) ? INFINITY : mo->peak_torque;
    for (int k = 0; k < 32; k++) {
      double w = w0 * k / 31.0;
      double t = mo->torque_constant * (V - ke * w) / Rh;
      env[nenv][0] = w * rpm, env[nenv][1] = fmin(fmax(t, 0.0), cap), nenv++;
    }
  }
  // the continuous zone ends where the bus can no longer give the continuous torque
  double cont_to = NAN;
  if (nenv && !isnan(mo->continuous_torque)) {
    double Rh = ts_motor_resistance(mo, Tref);
    cont_to = (V - mo->continuous_torque * Rh / mo->torque_constant) / ke * rpm;
    if (cont_to < 0) cont_to = 0;
  }
  ts_plot_points_extra ex = {mo->continuous_torque,
                             cont_to,
                             sqrt(sum_w2 / dur),
                             jm->train.motor_rms,
                             speed_peak,
                             torque_peak,
                             "bus voltage limit (hot winding)"};
  char title[160], path[PATH_MAX_LEN];
  snprintf(title, sizeof title, "%s: motor on its torque-speed diagram", j->name);
  int tag = R->plot_count;
  plot_path(R, path, sizeof path);
  ts_status st =
      ts_plot_operating_points_ex(path, title, "|ω motor| (rpm)", "|τ motor| (N m)", sp, tq, ns,
                                  nenv ? (const double(*)[2])env : NULL, nenv, mo->peak_torque,
                                  isnan(mo->max_speed) ? NAN : mo->max_speed * rpm, &ex, 860, 400);
  if (st != TS_OK) return fail(R, st, "cannot draw the motor diagram of joint '%s'", j->name);
  inline_svg(html, path, tag);
  {
    char a1[48], a2[48], a3[48], a4[48];
    fprintf(html,
            "<p class=\"note\">The motor on its torque-speed diagram: every sample's |&omega;| "
            "and |&tau;| at the motor; the continuous torque %s%s; the peak torque %s",
            q(a1, sizeof a1, mo->continuous_torque, "N m"),
            isnan(mo->max_speed) ? " (no maximum speed rated)" : " to the maximum speed",
            q(a2, sizeof a2, mo->peak_torque, "N m"));
    if (nenv) {
      fputs(
          "; the torque the bus allows, k<sub>t</sub> (V &minus; k<sub>e</sub> &omega;) / R at "
          "the hottest winding, which also ends the continuous zone",
          html);
    } else {
      fputs(
          "; no bus-voltage line: the motor's torque constant, resistance or the bus voltage "
          "is not known",
          html);
    }
    fprintf(html, "; the RMS point (RMS speed, RMS torque %s) and the peak point (%s).</p>\n",
            q(a3, sizeof a3, jm->train.motor_rms, "N m"), q(a4, sizeof a4, torque_peak, "N m"));
  }

  // the winding from a cold start: each step exact (ts_thermal_step), the cycle repeated until
  // its start is within 1 % of the periodic one (at most 200 cycles drawn)
  if (isnan(mo->thermal_resistance) || isnan(mo->thermal_time_constant) || isnan(mo->resistance) ||
      isnan(mo->torque_constant)) {
    return TS_OK;
  }
  double ambient = ts_budget_ambient(R->r->budget);
  double settle = jm->train.settle_time;
  double nc = isfinite(settle) && dur > 0 ? ceil(settle / dur) + 1 : 1;
  int cycles = nc > 200 ? 200 : (int)nc;
  if (cycles < 2) cycles = 2;
  // thin to at most 2000 points a cycle
  size_t stride = ns > 2000 ? ns / 2000 + 1 : 1, per = (ns + stride - 1) / stride;
  double* tt = malloc((size_t)cycles * per * sizeof *tt);
  double* TT = malloc((size_t)cycles * per * sizeof *TT);
  if (!tt || !TT) {
    free(tt), free(TT);
    return fail(R, TS_ERR_NOMEM, "out of memory");
  }
  double x = 0;
  size_t np = 0;
  for (int c = 0; c < cycles; c++) {
    for (size_t k = 0; k < ns; k++) {
      if (k > 0) {
        double a = 1, b = 0, i2 = 0.5 * (cur[k] * cur[k] + cur[k - 1] * cur[k - 1]);
        ts_thermal_step(mo, ambient, i2, tr->t[k] - tr->t[k - 1], &a, &b);
        x = a * x + b;
      }
      if (k % stride == 0) tt[np] = c * dur + (tr->t[k] - tr->t[0]), TT[np] = ambient + x, np++;
    }
  }
  ts_plot_series ws = {"winding", tt, TT, np};
  ts_plot_hline wl[2] = {{"max winding temperature", mo->max_winding_temperature},
                         {"settled peak", jm->train.winding_max}};
  snprintf(title, sizeof title, "%s: winding temperature, the cycle repeated from %g °C", j->name,
           ambient);
  tag = R->plot_count;
  plot_path(R, path, sizeof path);
  st = ts_plot_lines(path, title, "t (s)", "T (°C)", &ws, 1, wl, 2, 860, 340);
  free(tt), free(TT);
  if (st != TS_OK) return fail(R, st, "cannot draw the winding of joint '%s'", j->name);
  inline_svg(html, path, tag);
  {
    char a1[48], a2[48];
    fprintf(html,
            "<p class=\"note\">The winding temperature, the cycle repeated from %g &deg;C: it "
            "settles within 1 %% of its periodic rise after %s; the settled cycle starts at %s "
            "and peaks at %.4g &deg;C%s.</p>\n",
            ambient, q(a1, sizeof a1, settle, "s"), q(a2, sizeof a2, jm->train.winding_start, "°C"),
            jm->train.winding_max,
            isnan(mo->max_winding_temperature) ? " (no winding limit rated)" : "");
  }
  return TS_OK;
}

// torque of joint i against time with its terms and limits, and its operating points
static ts_status plot_joint(rep* R, FILE* html, int i) {
  const ts_model* m = R->m;
  const ts_traj* tr = R->in->traj;
  const ts_joint* j = &m->joints[i];
  const ts_joint_check* c = &R->r->check[i];
  size_t ns = tr->ns, n = (size_t)m->n;
  double* y = R->buf;  // (1 + TS_TERM_COUNT) series of ns
  // tau and the terms that matter (over 0.1 % of the peak)
  ts_plot_series s[1 + TS_TERM_COUNT];
  static const char* names[TS_TERM_COUNT] = {"inertial M q̈",  "Coriolis C q̇", "gravity G",
                                             "rotor N² Jm q̈", "friction",     "spring",
                                             "external Jᵀ w"};
  int count = 0;
  double peak = R->r->joint[i].peak;
  for (size_t k = 0; k < ns; k++) y[k] = R->in->tau[k * n + (size_t)i];
  s[count++] = (ts_plot_series){"τ total", tr->t, y, ns};
  for (int t = 0; t < TS_TERM_COUNT; t++) {
    double* yt = y + (size_t)count * ns;
    double big = 0;
    for (size_t k = 0; k < ns; k++) {
      yt[k] = R->in->terms[(k * TS_TERM_COUNT + (size_t)t) * n + (size_t)i];
      big = fmax(big, fabs(yt[k]));
    }
    if (big > 1e-3 * peak) s[count++] = (ts_plot_series){names[t], tr->t, yt, ns};
  }
  if (j->type == TS_JOINT_PRISMATIC) s[0].label = "F total";
  // the gear's flange torque tau - N^2 J qdd, where the joint has a drive train
  double* yf = y + (size_t)count * ns;
  if (ts_drivetrain_any(&j->train)) {
    double NJ = j->act.gear_ratio * j->act.gear_ratio * j->act.rotor_inertia;
    for (size_t k = 0; k < ns; k++) yf[k] = y[k] - NJ * tr->qdd[k * n + (size_t)i];
    s[count++] = (ts_plot_series){"flange τ − N² J q̈", tr->t, yf, ns};
  }
  // the limits, those within reach of the data (a far one would flatten every curve; the note
  // under the plot names it)
  double top = 0;
  for (int k = 0; k < count; k++) {
    for (size_t t = 0; t < ns; t++) top = fmax(top, fabs(s[k].y[t]));
  }
  ts_plot_hline h[8];
  int nh = 0;
  struct {
    const char* label;
    double v;
  } lim[4] = {{"± peak limit", c->limit[TS_LIMIT_PEAK]},
              {"± continuous (RMS) limit", c->limit[TS_LIMIT_CONTINUOUS]},
              {"± gear repeated peak", c->limit[TS_LIMIT_GEAR_PEAK]},
              {"± gear average-torque limit", c->limit[TS_LIMIT_GEAR_AVERAGE]}};
  char off[256] = "";
  for (int k = 0; k < 4; k++) {
    if (isnan(lim[k].v)) continue;
    if (lim[k].v > 2.5 * top && top > 0) {
      size_t ol = strlen(off);
      snprintf(off + ol, sizeof off - ol, "%s%s %.4g %s", ol ? "; " : "", lim[k].label + 3,
               lim[k].v, effort_unit(j));
      continue;
    }
    h[nh++] = (ts_plot_hline){lim[k].label, lim[k].v};
    h[nh++] = (ts_plot_hline){lim[k].label, -lim[k].v};
  }
  char title[128], path[PATH_MAX_LEN];
  snprintf(title, sizeof title, "%s: %s and its terms", j->name,
           j->type == TS_JOINT_PRISMATIC ? "force" : "torque");
  int tag = R->plot_count;
  plot_path(R, path, sizeof path);
  ts_status st = ts_plot_lines(path, title, "t (s)", effort_symbol(j), s, count, h, nh, 860, 420);
  if (st != TS_OK) return fail(R, st, "cannot draw the torque plot of joint '%s'", j->name);
  inline_svg(html, path, tag);
  if (off[0]) {
    fputs("<p class=\"note\">Off the scale of the data, so not drawn: ", html);
    html_text(html, off);
    fputs(".</p>\n", html);
  }

  // operating points |qd|, |tau| against the envelope and the peak / speed box
  double* sp = y;
  double* tq = y + ns;
  for (size_t k = 0; k < ns; k++) {
    sp[k] = fabs(tr->qd[k * n + (size_t)i]);
    tq[k] = fabs(R->in->tau[k * n + (size_t)i]);
  }
  char xl[64], yl[64];
  snprintf(xl, sizeof xl, "|q̇| (%s)", speed_unit(j));
  snprintf(yl, sizeof yl, j->type == TS_JOINT_PRISMATIC ? "|F| (N)" : "|τ| (N m)");
  snprintf(title, sizeof title, "%s: operating points", j->name);
  tag = R->plot_count;
  plot_path(R, path, sizeof path);
  // the limits' box only where it is within reach of the data, as for the torque plot
  double smax = 0, tmax = 0, lpk = c->limit[TS_LIMIT_PEAK], lsp = c->limit[TS_LIMIT_SPEED];
  for (size_t k = 0; k < ns; k++) smax = fmax(smax, sp[k]), tmax = fmax(tmax, tq[k]);
  char far[160] = "";
  if (!isnan(lpk) && tmax > 0 && lpk > 2.5 * tmax) {
    snprintf(far, sizeof far, "peak limit %.4g %s", lpk, effort_unit(j));
    lpk = NAN;
  }
  if (!isnan(lsp) && smax > 0 && lsp > 2.5 * smax) {
    size_t fl = strlen(far);
    snprintf(far + fl, sizeof far - fl, "%sspeed limit %.4g %s", fl ? "; " : "", lsp,
             speed_unit(j));
    lsp = NAN;
  }
  st =
      ts_plot_operating_points(path, title, xl, yl, sp, tq, ns, (const double(*)[2])j->act.envelope,
                               j->act.n_envelope, lpk, lsp, 860, 380);
  if (st != TS_OK) return fail(R, st, "cannot draw the operating points of joint '%s'", j->name);
  inline_svg(html, path, tag);
  if (far[0]) {
    fputs("<p class=\"note\">Off the scale of the data, so not drawn: ", html);
    html_text(html, far);
    fputs(".</p>\n", html);
  }

  // the motion itself
  double* pq = y;
  double* pv = y + ns;
  double* pa = y + 2 * ns;
  for (size_t k = 0; k < ns; k++) {
    pq[k] = tr->q[k * n + (size_t)i];
    pv[k] = tr->qd[k * n + (size_t)i];
    pa[k] = tr->qdd[k * n + (size_t)i];
  }
  int pr = j->type == TS_JOINT_PRISMATIC;
  ts_plot_series mv[3] = {{pr ? "x (m)" : "q (rad)", tr->t, pq, ns},
                          {pr ? "ẋ (m/s)" : "q̇ (rad/s)", tr->t, pv, ns},
                          {pr ? "ẍ (m/s²)" : "q̈ (rad/s²)", tr->t, pa, ns}};
  snprintf(title, sizeof title, "%s: position, velocity and acceleration", j->name);
  tag = R->plot_count;
  plot_path(R, path, sizeof path);
  st = ts_plot_lines(path, title, "t (s)", pr ? "x, ẋ, ẍ" : "q, q̇, q̈", mv, 3, NULL, 0, 860, 300);
  if (st != TS_OK) return fail(R, st, "cannot draw the motion of joint '%s'", j->name);
  inline_svg(html, path, tag);
  if (j->train.motor.given) {
    if ((st = plot_motor(R, html, i)) != TS_OK) return st;
  }
  return TS_OK;
}

//------------------------------------------------------------------------------------------------
// Text
//------------------------------------------------------------------------------------------------

static const char* pct(char* b, size_t sz, double v) {
  if (!isfinite(v)) {
    snprintf(b, sz, "-");
  } else {
    snprintf(b, sz, "%.1f%%", 100 * v);
  }
  return b;
}

static const char* css =
    "body{font-family:system-ui,-apple-system,'Segoe UI',Roboto,'DejaVu Sans',sans-serif;"
    "color:#1f2328;background:#fff;margin:0}"
    "main{max-width:1040px;margin:0 auto;padding:24px 28px 48px}"
    "h1{font-size:26px;margin:8px 0 4px}h2{font-size:20px;margin:36px 0 10px;"
    "border-bottom:1px solid #d0d7de;padding-bottom:6px}h3{font-size:16px;margin:24px 0 6px}"
    ".sub{color:#57606a;margin:0 0 18px}"
    ".verdict{display:inline-block;font-weight:600;padding:6px 14px;border-radius:6px;"
    "margin:6px 0 12px}.pass{background:#dafbe1;color:#116329}"
    ".fail{background:#ffebe9;color:#a40e26}.none{background:#eaeef2;color:#424a53}"
    "table{border-collapse:collapse;width:100%;font-size:14px;margin:8px 0 16px;display:block;"
    "overflow-x:auto}"
    "th,td{padding:6px 8px;border-bottom:1px solid #e6e9ed;text-align:right;"
    "font-variant-numeric:tabular-nums;white-space:nowrap}th{background:#f6f8fa;font-weight:600;"
    "white-space:normal}"
    "th:first-child,td:first-child{text-align:left}td.bad{color:#a40e26;font-weight:600}"
    "td.warn{color:#9a6700}svg{max-width:100%;height:auto;display:block;margin:8px 0 16px}"
    ".note{color:#57606a;font-size:13px}code{font-size:13px}"
    "table.sel{display:table;table-layout:fixed}"
    "table.sel td,table.sel th{white-space:normal;text-align:left;vertical-align:top;"
    "overflow-wrap:anywhere}"
    "table.sel td:nth-child(5),table.sel th:nth-child(5),table.sel td:nth-child(7)"
    "{text-align:right}"
    "@page{size:A4 landscape;margin:10mm}"
    "@media print{main{max-width:none;padding:0}table{display:table;overflow:visible;"
    "font-size:8.5px;width:100%;table-layout:auto}th,td{padding:2px 3px;white-space:normal;"
    "word-break:break-word}h2{break-after:avoid}h3{break-after:avoid}svg{break-inside:avoid;"
    "max-width:100%}.verdict{border:1px solid #999}}";

// cell class for a utilisation
static const char* util_class(double u, double margin) {
  if (!isfinite(u)) return "";
  if (u > 1) return "bad";
  if (u > 1 - margin) return "warn";
  return "";
}

// a value of a drive-train check, speeds in rpm
static const char* train_value(char* b, size_t sz, double v, ts_limit k, const ts_joint* j) {
  if (isnan(v)) return "&ndash;";
  if (k == TS_LIMIT_GEAR_INPUT_SPEED || k == TS_LIMIT_GEAR_AVERAGE_SPEED ||
      k == TS_LIMIT_MOTOR_SPEED) {
    snprintf(b, sz, "%.5g rpm", v * 60.0 / (2.0 * 3.14159265358979323846));
  } else if (isinf(v)) {
    snprintf(b, sz, k == TS_LIMIT_GEAR_LIFE ? "unlimited" : "inf (runs away)");
  } else {
    const char* u = ts_limit_unit(k, j->type);
    snprintf(b, sz, "%.4g %s", v, strcmp(u, "N*m") == 0 ? "N m" : u);
  }
  return b;
}

// every check of every part, a row each: what a gear or motor maker rates it by
// report --stop: per joint the worst stopping time, distance and gear torque over the starts
static void write_stop_html(FILE* f, const ts_model* m, const ts_stop_summary* s, double margin) {
  char a[64], b[64], c[64], d[64];
  static const char* const what[TS_STOP_COUNT] = {
      "category 0: the power cut, the brakes hold after their engage time",
      "category 1: the drives decelerate at their limit, then brake"};
  int pass = ts_stop_pass(m, s, margin);
  fprintf(f, "<h2>Emergency stops</h2>\n<div class=\"verdict %s\">%s</div>\n",
          pass ? "pass" : "fail",
          pass ? "every stop ends with the arm held and every gear within its momentary peak"
               : "a stop fails: see the table and the note");
  fprintf(f,
          "<p class=\"note\">%s; from %zu of the %zu samples; RK4 at %g ms (at half the step the "
          "worst figures change by %.2g %%).</p>\n",
          what[s->opt.category], s->starts, s->samples, 1e3 * s->opt.h, 100 * s->error);
  fputs(
      "<table><tr><th>joint</th><th>stopping time</th><th>from t</th><th>stopping distance</th>"
      "<th>from t</th><th>gear torque</th><th>at +t</th><th>from t</th><th>momentary peak</th>"
      "<th>use</th></tr>\n",
      f);
  for (int i = 0; i < m->n; i++) {
    const ts_joint* j = &m->joints[i];
    const ts_stop_worst* w = &s->worst[i];
    double lim = ts_stop_gear_limit(j), use = w->flange.flange / lim;
    fputs("<tr><td>", f);
    html_text(f, j->name);
    fprintf(f, "</td><td>%s</td><td>%.3f s</td>", q(a, sizeof a, w->time.time, "s"),
            s->t[w->time_sample]);
    fprintf(f, "<td>%s</td><td>%.3f s</td>",
            q(b, sizeof b, w->distance.distance, j->type == TS_JOINT_REVOLUTE ? "rad" : "m"),
            s->t[w->distance_sample]);
    fprintf(f, "<td>%s</td><td>%.3f s</td><td>%.3f s</td>",
            q(c, sizeof c, w->flange.flange, effort_unit(j)), w->flange.flange_time,
            s->t[w->flange_sample]);
    if (isfinite(lim)) {
      fprintf(f, "<td>%s</td><td class=\"%s\">%s</td></tr>\n", q(d, sizeof d, lim, effort_unit(j)),
              util_class(use, margin), pct(a, sizeof a, use));
    } else {
      fputs("<td>&ndash;</td><td>&ndash;</td></tr>\n", f);
    }
  }
  fputs("</table>\n", f);
  if (s->failed_sample != SIZE_MAX) {
    fprintf(f, "<p class=\"note\">In the stop from t = %.3f s, ", s->t[s->failed_sample]);
    html_text(f, m->joints[s->failed_joint].name);
    fprintf(f, " %s, %.3f s after the signal (the search ends there).</p>\n",
            ts_stop_end_text(s->failed_end), s->failed_time);
  }
  fputs(
      "<p class=\"note\">Stopping time and distance as ISO 10218-1 reports them (the worst over "
      "every start of the cycle; the distance is the path travelled). The gear carries the "
      "brake's (or drive's) torque less the rotor's N&sup2; J q̈; the brake is dry friction of "
      "band N T<sub>hold</sub> at the joint.</p>\n",
      f);
}

static void write_train_html(FILE* f, const ts_check_result* r) {
  const ts_model* m = r->m;
  int any = 0;
  for (int i = 0; i < m->n; i++) any |= r->joint[i].train.has;
  if (!any) return;
  fputs(
      "<h2>Drive-train checks</h2>\n<table><tr><th>joint</th><th>part.limit</th><th>value</th>"
      "<th>limit</th><th>use</th></tr>\n",
      f);
  for (int i = 0; i < m->n; i++) {
    const ts_joint* j = &m->joints[i];
    const ts_joint_check* c = &r->check[i];
    if (!r->joint[i].train.has) continue;
    int first = 1;
    for (int k = TS_LIMIT_LUMPED; k < TS_LIMIT_COUNT; k++) {
      if (!ts_limit_applies(j, (ts_limit)k) || isnan(c->limit[k])) continue;
      char a[48], b[48], d[32];
      fputs("<tr><td>", f);
      if (first) html_text(f, j->name);
      first = 0;
      fprintf(f,
              "</td><td style=\"text-align:left\">%s</td><td>%s</td><td>%s%s</td>"
              "<td class=\"%s\">%s</td></tr>\n",
              ts_limit_name((ts_limit)k), train_value(a, sizeof a, c->value[k], (ts_limit)k, j),
              k == TS_LIMIT_GEAR_LIFE ? "&ge; " : "",
              train_value(b, sizeof b, c->limit[k], (ts_limit)k, j),
              util_class(c->util[k], r->margin), pct(d, sizeof d, c->util[k]));
    }
  }
  const ts_arm_metrics* a = r->arm;
  fprintf(f,
          "</table>\n<p class=\"note\">The gear is checked on its flange torque "
          "&tau; &minus; N&sup2;J q&#776;, the motor after the gear's losses; the gear's life is "
          "Harmonic Drive's L10 for this cycle repeated; the winding's temperature is that of "
          "the cycle repeated until periodic, its use the share of the allowed rise above "
          "ambient. Bus: peak draw %.4g W, peak regeneration %.4g W; per cycle %.4g J drawn, "
          "%.4g J regenerated",
          a->peak_power, a->regen_peak, a->energy_used, a->energy_returned);
  if (!isnan(a->braking_energy)) {
    fprintf(f, ", %.4g J burnt in the braking resistor (peak %.4g W)", a->braking_energy,
            a->braking_peak);
  }
  fputs(".</p>\n", f);
}

// where the limits came from, as one sentence ("" when they are the model file's own)
static void limits_source(const ts_model* m, int md, char* b, size_t sz) {
  b[0] = '\0';
  if (m->effort_as == TS_EFFORT_NONE && !m->overlay) return;
  size_t k = 0;
  if (m->effort_as != TS_EFFORT_NONE) {
    int c = m->effort_as == TS_EFFORT_CONTINUOUS;
    int w = snprintf(b, sz,
                     "URDF %s<limit effort>%s read as the %s rating of each joint (%s--effort-as "
                     "%s%s)",
                     md ? "`" : "", md ? "`" : "", c ? "continuous" : "peak", md ? "`" : "",
                     c ? "continuous" : "peak", md ? "`" : "");
    k = w > 0 && (size_t)w < sz ? (size_t)w : 0;
  }
  if (m->overlay) {
    snprintf(b + k, sz - k, "%sactuator overlay %s%s%s", k ? "; " : "", md ? "`" : "", m->overlay,
             md ? "`" : "");
  }
}

// x > 0 cut to `digits` significant digits (a speed factor that, pasted back, still passes)
static double round_down(double x, int digits) {
  if (!(x > 0) || !isfinite(x)) return x;
  double p = pow(10.0, floor(log10(x)) - (digits - 1));
  double r = floor(x / p) * p;
  char buf[64];
  snprintf(buf, sizeof buf, "%.*g", digits, r);
  return strtod(buf, NULL) > x ? r - p : r;
}

// the budget: its file and required life, as one sentence ("" without a budget)
static void budget_sentence(const ts_check_result* r, char* b, size_t sz) {
  b[0] = '\0';
  const ts_budget* bu = r->budget;
  size_t k = 0;
  if (bu) {
    int w = snprintf(b, sz, "Budget %s", bu->source ? bu->source : "");
    k = w > 0 && (size_t)w < sz ? (size_t)w : 0;
    if (!isnan(bu->life) && k < sz) {
      w = snprintf(b + k, sz - k, "; required gear life %.6g h", bu->life);
      k += w > 0 && (size_t)w < sz - k ? (size_t)w : 0;
    }
  }
  if (k && k + 1 < sz) {
    b[k] = '.', b[k + 1] = '\0';
  }
}

// the headroom of joint i's binding limit: in its unit, and as the share of the limit it leaves
// below (1 - margin) x limit (for the life: hours above the required life over (1 - margin))
static void headroom(const ts_check_result* r, int i, char* b, size_t sz) {
  const ts_joint_check* c = &r->check[i];
  ts_limit k = c->binding;
  if (k >= TS_LIMIT_COUNT || isnan(c->limit[k])) {
    snprintf(b, sz, "-");
    return;
  }
  const ts_joint* j = &r->m->joints[i];
  double keep = 1.0 - r->margin, h;
  const char* u = ts_limit_unit(k, j->type);
  if (k == TS_LIMIT_GEAR_LIFE) {
    h = c->value[k] - c->limit[k] / keep;
  } else if (k == TS_LIMIT_MOTOR_TEMPERATURE) {
    double amb = ts_budget_ambient(r->budget);
    h = keep * (c->limit[k] - amb) - (c->value[k] - amb);
    u = "K";
  } else if (k == TS_LIMIT_ENVELOPE) {
    h = keep - c->value[k];
    u = "of the curve";
  } else {
    h = keep * c->limit[k] - c->value[k];
  }
  snprintf(b, sz, "%.4g %s (%.1f %% of the limit)", h, strcmp(u, "N*m") == 0 ? "N m" : u,
           100 * (keep - c->util[k]));
}

// the gear and motor chosen for every joint, why, and with what headroom
static void write_selection_html(rep* R, FILE* f) {
  const ts_report_input* in = R->in;
  const ts_parts_selection* sel = in->parts_sel;
  const ts_parts* P = in->parts;
  const ts_model* m = R->m;
  char a[96], b[96];
  fputs("<h2>Selected drive trains</h2>\n", f);
  fprintf(f, "<div class=\"verdict %s\">%s</div>\n", sel->all_fit ? "pass" : "fail",
          sel->all_fit ? "a gear and a motor for every joint, re-checked with all of them in the "
                         "model"
                       : "no pair passes at some joint: the closest is shown");
  fputs("<p class=\"sub\">From ", f);
  html_text(f, in->parts_source ? in->parts_source : "");
  fprintf(f,
          ": for each joint, from the tip to the base, the lightest gear and motor pair that "
          "passes every limit of the drive train with margin %g (%d passes until no choice "
          "changed).</p>\n",
          R->r->margin, sel->passes);
  fputs(
      "<table class=\"sel\"><tr><th>joint</th><th>gear</th><th>motor</th><th>binding limit</th>"
      "<th>use</th><th>headroom</th><th>mass</th><th>runner-up, and why it lost</th></tr>\n",
      f);
  for (int i = 0; i < m->n; i++) {
    const ts_parts_choice* c = &sel->joint[i];
    fputs("<tr><td>", f);
    html_text(f, m->joints[i].name);
    fputs("</td>", f);
    if (c->gear < 0) {
      fputs("<td colspan=\"7\">no gear and motor pair to consider</td></tr>\n", f);
      continue;
    }
    const ts_gear_entry* g = &P->gears[c->gear];
    const ts_motor_entry* mo = &P->motors[c->motor];
    fputs("<td style=\"text-align:left\"><b>", f);
    html_text(f, g->name);
    fprintf(f, "</b><br>%s:1, repeated peak %s, average %s</td><td style=\"text-align:left\"><b>",
            q(a, sizeof a, g->gear.ratio, ""), q(b, sizeof b, g->gear.repeated_peak, "N m"),
            q(a + 48, 48, g->gear.average_torque_limit, "N m"));
    html_text(f, mo->name);
    fprintf(f, "</b><br>kt %s, continuous %s</td>",
            q(a, sizeof a, mo->motor.torque_constant, "N m/A"),
            q(b, sizeof b, mo->motor.continuous_torque, "N m"));
    const ts_joint_check* jc = &R->r->check[i];
    char bl[64];
    if (jc->binding >= TS_LIMIT_COUNT) {
      snprintf(bl, sizeof bl, "-");
    } else {
      snprintf(bl, sizeof bl, "%s%s", jc->binding < TS_LIMIT_LUMPED ? "joint's " : "",
               ts_limit_name(jc->binding));
    }
    fprintf(f, "<td>%s</td><td class=\"%s\">%s</td>", bl, util_class(jc->max_util, R->r->margin),
            pct(a, sizeof a, jc->max_util));
    headroom(R->r, i, b, sizeof b);
    fprintf(f,
            "<td style=\"white-space:normal\">%s</td><td>%s</td><td "
            "style=\"text-align:left;white-space:normal\">",
            b, q(a, sizeof a, c->mass, c->mass_unknown ? "kg + unknown" : "kg"));
    if (c->runner_gear >= 0) {
      html_text(f, P->gears[c->runner_gear].name);
      fputs(" + ", f);
      html_text(f, P->motors[c->runner_motor].name);
      double rm = 0;
      const ts_gear_entry* rg = &P->gears[c->runner_gear];
      const ts_motor_entry* rmo = &P->motors[c->runner_motor];
      rm = (isnan(rg->gear.mass) ? 0 : rg->gear.mass) +
           (isnan(rmo->motor.mass) ? 0 : rmo->motor.mass);
      if (rm - c->mass > 1e-9) {
        fprintf(f, ": passes too, %.3g kg heavier", rm - c->mass);
      } else if (c->mass - rm > 1e-9) {
        fprintf(f,
                ": passes too and is %.3g kg lighter, but a catalogue gives not all of its "
                "ratings (fully rated pairs are tried first)",
                c->mass - rm);
      } else {
        fputs(": passes too, as light (later in the catalogue)", f);
      }
    } else {
      fputs(c->fits ? "no other pair passes" : "-", f);
    }
    fputs("</td></tr>\n", f);
    if (c->unchecked) {
      fputs(
          "<tr><td></td><td colspan=\"7\" class=\"note\">not checked, the catalogue gives no "
          "rating:",
          f);
      for (int k = 0; k < TS_LIMIT_COUNT; k++) {
        if (c->unchecked & (1u << k)) fprintf(f, " %s", ts_limit_name((ts_limit)k));
      }
      fputs("</td></tr>\n", f);
    }
  }
  fputs(
      "</table>\n<p class=\"note\">Use and headroom are the selected design's own check (below) "
      "at its binding limit; the headroom is what is left below (1 - margin) times the limit. "
      "An unknown catalogue inertia or mass counts 0, an empty efficiency the type's typical "
      "one (README).</p>\n",
      f);
  // the model as it was given
  const ts_check_result* ic = in->input_check;
  if (!ic) return;
  int worst = -1;
  for (int i = 0; i < m->n; i++) {
    if (ic->check[i].binding < TS_LIMIT_COUNT &&
        (worst < 0 || ic->check[i].max_util > ic->check[worst].max_util)) {
      worst = i;
    }
  }
  fputs("<h3>The input model as given</h3>\n<p>", f);
  fprintf(f, "%s", ic->pass ? "Its own limits hold" : "Its own limits do not hold");
  if (worst >= 0) {
    fputs(" (closest: ", f);
    html_text(f, m->joints[worst].name);
    fprintf(f, " %s at %.1f%%)", ts_limit_name(ic->check[worst].binding),
            100 * ic->check[worst].max_util);
  }
  fputs(
      ". Every table and plot below is the selected design's.</p>\n<table><tr><th>joint</th>"
      "<th>binding limit (input model)</th><th>use</th><th>peak |τ|</th><th>RMS</th></tr>\n",
      f);
  for (int i = 0; i < m->n; i++) {
    const ts_joint_check* c = &ic->check[i];
    fputs("<tr><td>", f);
    html_text(f, m->joints[i].name);
    fprintf(f, "</td><td>%s</td><td class=\"%s\">%s</td><td>%s</td><td>%s</td></tr>\n",
            c->binding < TS_LIMIT_COUNT ? ts_limit_name(c->binding) : "no limit",
            util_class(c->max_util, ic->margin), pct(a, sizeof a, c->max_util),
            q(b, sizeof b, ic->joint[i].peak, effort_unit(&m->joints[i])),
            q(a + 48, 48, ic->joint[i].rms, effort_unit(&m->joints[i])));
  }
  fputs("</table>\n", f);
}

// the date the report is written (UTC); SOURCE_DATE_EPOCH, where set, for a reproducible page
static void report_date(char* b, size_t sz) {
  const char* e = getenv("SOURCE_DATE_EPOCH");
  time_t now = e && *e ? (time_t)strtoll(e, NULL, 10) : time(NULL);
  struct tm tm;
  if (!gmtime_r(&now, &tm)) {
    snprintf(b, sz, "(date unknown)");
    return;
  }
  strftime(b, sz, "%Y-%m-%d %H:%M UTC", &tm);
}

// what the numbers rest on, beyond the model and the trajectory
static int assumptions(const rep* R, const char* items[8], char buf[8][400]) {
  const ts_check_result* r = R->r;
  int n = 0, trains = 0, motors = 0;
  for (int i = 0; i < R->m->n; i++) {
    trains |= r->joint[i].train.has;
    motors |= R->m->joints[i].train.motor.given;
  }
  snprintf(buf[n], sizeof buf[n],
           "Velocities and accelerations are the trajectory's qd./qdd. columns; where a file has "
           "none they are derived by the interpolating cubic spline (not-a-knot ends).");
  items[n] = buf[n], n++;
  snprintf(buf[n], sizeof buf[n],
           "Gear losses act in the direction the power flows: the motor gives tau/(N eta) when it "
           "drives, tau eta/N when the load drives it; eta is one number per gear (a catalogue row "
           "without one: strain wave 0.70, planetary 0.90, cycloidal 0.85, belt 0.95).");
  items[n] = buf[n], n++;
  if (motors) {
    snprintf(buf[n], sizeof buf[n],
             "Windings: a first-order model to an ambient of %.4g C, the cycle repeated until "
             "periodic; copper's resistance rises 0.393 %%/K above 20 C; the voltage is taken at "
             "the hottest winding allowed.",
             ts_budget_ambient(r->budget));
    items[n] = buf[n], n++;
  }
  if (trains) {
    snprintf(buf[n], sizeof buf[n],
             "Gear life is Harmonic Drive's L10 for the cycle repeated, rated_life (T_r/T_av)^p "
             "(n_r/n_av); bearing ratings are each checked alone, as the catalogues state them.");
    items[n] = buf[n], n++;
  }
  if (R->in->parts_sel) {
    snprintf(buf[n], sizeof buf[n],
             "An unknown catalogue inertia or mass counts 0; motors without a continuous rating "
             "or a winding model are not candidates.");
    items[n] = buf[n], n++;
  }
  return n;
}

static void write_assumptions_html(const rep* R, FILE* f) {
  const char* items[8];
  char buf[8][400];
  int n = assumptions(R, items, buf);
  fputs("<details open><summary class=\"sub\">Assumptions</summary><ul class=\"note\">", f);
  for (int k = 0; k < n; k++) {
    fputs("<li>", f);
    html_text(f, items[k]);
    fputs("</li>", f);
  }
  fputs("</ul></details>\n", f);
}

static void write_html(rep* R, FILE* f, ts_status* st) {
  const ts_model* m = R->m;
  const ts_check_result* r = R->r;
  char a[64], b[64], c2[64], d[64], e[64];
  fputs("<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n<title>", f);
  html_text(f, m->name);
  fprintf(f, " actuator sizing</title>\n<style>%s</style></head>\n<body><main>\n", css);
  fputs("<h1>Actuator sizing: ", f);
  html_text(f, m->name);
  fputs("</h1>\n<p class=\"sub\">model <code>", f);
  html_text(f, R->in->model_path);
  fputs("</code>, trajectory <code>", f);
  html_text(f, R->in->traj_path);
  fprintf(f,
          "</code>: %zu samples over %.4g s at speed factor %g; %s dynamics; margin %g; "
          "torquesize %s</p>\n",
          r->arm->samples, r->arm->duration, r->speed,
          r->method == TS_METHOD_RNE ? "Newton-Euler" : "Lagrange-Euler", r->margin, ts_version());
  {
    char when[64];
    report_date(when, sizeof when);
    fputs("<p class=\"sub\">Project ", f);
    html_text(f, m->name);
    fprintf(f, " &middot; written %s &middot; torquesize %s</p>\n", when, ts_version());
  }
  write_assumptions_html(R, f);
  char src[768];
  limits_source(m, 0, src, sizeof src);
  if (src[0]) {
    fputs("<p class=\"sub\">Limits: ", f);
    html_text(f, src);
    fputs(".</p>\n", f);
  }
  budget_sentence(r, src, sizeof src);
  if (src[0]) {
    fputs("<p class=\"sub\">", f);
    html_text(f, src);
    fputs("</p>\n", f);
  }
  int worst = -1;
  for (int i = 0; i < m->n; i++) {
    if (r->check[i].binding < TS_LIMIT_COUNT &&
        (worst < 0 || r->check[i].max_util > r->check[worst].max_util)) {
      worst = i;
    }
  }
  int limits = ts_check_limit_count(r->check, m->n);
  fprintf(f, "<div class=\"verdict %s\">%s",
          !limits   ? "none"
          : r->pass ? "pass"
                    : "fail",
          !limits   ? "NO LIMITS: the model sets none, so nothing was checked"
          : r->pass ? "PASS: every limit holds"
                    : "FAIL: a limit is exceeded");
  if (worst >= 0) {
    fputs(" &middot; closest to its limit: ", f);
    html_text(f, m->joints[worst].name);
    fprintf(f, " %s at %.1f%%", ts_limit_name(r->check[worst].binding),
            100 * r->check[worst].max_util);
  }
  fputs("</div>\n", f);
  if (!isnan(r->max_speed_factor)) {
    if (r->speed_rule == TS_SPEED_KEEP_DWELLS) {
      fprintf(f,
              "<p>Fastest: the motion between rests holds every limit up to <b>%.4g&times;</b> "
              "its speed, the dwells (%.4g s) kept: a cycle of %.4g s (from %.4g s); then ",
              round_down(r->max_speed_factor, 4), r->dwell_time, r->max_speed_cycle,
              r->search_duration);
    } else {
      fprintf(f,
              "<p>Fastest: the cycle holds every limit up to <b>%.4g&times;</b> its speed "
              "(<code>--speed %.4g</code>, the dwells scaled too): a cycle of %.4g s (from "
              "%.4g s); then ",
              round_down(r->max_speed_factor, 4), round_down(r->max_speed_factor, 4),
              r->max_speed_cycle, r->search_duration);
    }
    html_text(f, r->binding ? r->binding : "");
    fputs(" binds.</p>\n", f);
  }
  if (R->in->parts_sel && R->in->parts) write_selection_html(R, f);

  fputs(
      "<h2>Model</h2>\n<table><tr><th>joint</th><th>type</th><th>kinematics</th>"
      "<th>segment</th><th>link mass</th><th>carried actuator</th><th>gear ratio</th>"
      "<th>N² Jm</th><th>peak limit</th><th>continuous</th><th>max speed</th></tr>\n",
      f);
  static const char* kin[TS_KIN_COUNT] = {"dh", "mdh", "origin + axis"};
  for (int i = 0; i < m->n; i++) {
    const ts_joint* j = &m->joints[i];
    const ts_actuator* ac = &j->act;
    fputs("<tr><td>", f);
    html_text(f, j->name);
    fprintf(f, "</td><td>%s</td><td>%s</td><td>%s</td>",
            j->type == TS_JOINT_PRISMATIC ? "prismatic" : "revolute", kin[j->kin],
            q(a, sizeof a, j->dv.length, "m"));
    fprintf(f, "<td>%s</td>", q(a, sizeof a, j->dv.link.mass, "kg"));
    fprintf(f, "<td>%s</td>",
            q(a, sizeof a, i + 1 < m->n ? ts_joint_carried_mass(&m->joints[i + 1]) : 0, "kg"));
    fprintf(f, "<td>%s</td>", ac->has_gear_ratio ? q(a, sizeof a, ac->gear_ratio, "") : "-");
    fprintf(f, "<td>%s</td>",
            q(a, sizeof a, ac->gear_ratio * ac->gear_ratio * ac->rotor_inertia, "kg m²"));
    fprintf(f, "<td>%s</td>", q(a, sizeof a, ac->peak, effort_unit(j)));
    fprintf(f, "<td>%s</td>", q(a, sizeof a, ac->continuous, effort_unit(j)));
    fprintf(f, "<td>%s</td></tr>\n", q(a, sizeof a, ac->max_speed, speed_unit(j)));
  }
  fprintf(f,
          "</table>\n<p class=\"note\">Gravity [%g, %g, %g] m/s²; payload %g kg in the tool "
          "frame. A joint's carried actuator is the next joint's, on this joint's link.</p>\n",
          m->gravity[0], m->gravity[1], m->gravity[2], m->payload.mass);
  char geo[2048];
  if (link_geometry(geo, sizeof geo, m)) {
    fputs("<p class=\"note\">", f);
    html_text(f, geo);
    fputs("</p>\n", f);
  }

  fputs("<h2>Utilisation</h2>\n", f);
  if ((*st = plot_overview(R, f)) != TS_OK) return;
  fputs(
      "<table><tr><th>joint</th><th>peak |τ|</th><th>at t</th><th>from</th><th>RMS</th>"
      "<th>max |q̇|</th><th>peak use</th><th>RMS use</th><th>speed use</th>"
      "<th>envelope use</th></tr>\n",
      f);
  for (int i = 0; i < m->n; i++) {
    const ts_joint* j = &m->joints[i];
    const ts_joint_metrics* jm = &r->joint[i];
    const ts_joint_check* c = &r->check[i];
    fputs("<tr><td>", f);
    html_text(f, j->name);
    fprintf(f, "</td><td>%s</td><td>%.3f s</td><td>%s</td><td>%s</td><td>%s</td>",
            q(a, sizeof a, jm->peak, effort_unit(j)), jm->peak_time, ts_term_name(jm->peak_term),
            q(b, sizeof b, jm->rms, effort_unit(j)),
            q(c2, sizeof c2, jm->max_speed, speed_unit(j)));
    for (int k = 0; k < TS_LIMIT_LUMPED; k++) {
      fprintf(f, "<td class=\"%s\">%s</td>", util_class(c->util[k], r->margin),
              pct(d, sizeof d, c->util[k]));
    }
    fputs("</tr>\n", f);
  }
  fputs(
      "</table>\n<p class=\"note\">Use is value / limit; a limit holds when the value is at "
      "most (1 - margin) times the limit. \"From\" is the term of the equation of motion that "
      "is largest at the peak.</p>\n",
      f);

  fputs(
      "<h2>For the drive train</h2>\n<table><tr><th>joint</th><th>holding |G|</th>"
      "<th>cubic mean</th><th>mean |q̇|</th><th>peak power</th><th>energy returned</th>"
      "<th>load / rotor inertia</th><th>motor peak</th><th>motor RMS</th></tr>\n",
      f);
  for (int i = 0; i < m->n; i++) {
    const ts_joint* j = &m->joints[i];
    const ts_joint_metrics* jm = &r->joint[i];
    fputs("<tr><td>", f);
    html_text(f, j->name);
    fprintf(f, "</td><td>%s</td><td>%s</td><td>%s</td><td>%s</td><td>%s</td>",
            q(a, sizeof a, jm->gravity_peak, effort_unit(j)),
            q(b, sizeof b, jm->cubic_mean, effort_unit(j)),
            q(c2, sizeof c2, jm->mean_speed, speed_unit(j)), q(d, sizeof d, jm->peak_power, "W"),
            q(e, sizeof e, jm->energy_returned, "J"));
    fprintf(f, "<td>%s</td><td>%s</td>", q(a, sizeof a, jm->inertia_ratio, ""),
            q(b, sizeof b, jm->motor_peak, "N m"));
    fprintf(f, "<td>%s</td></tr>\n", q(c2, sizeof c2, jm->motor_rms, "N m"));
  }
  fprintf(f,
          "</table>\n<p class=\"note\">Whole arm: peak power %.4g W at t = %.3f s; per cycle "
          "%.4g J drawn and %.4g J regenerated (for a shared DC bus). The cubic mean is "
          "(&Sigma; |q̇| dt |τ|&sup3; / &Sigma; |q̇| dt)<sup>1/3</sup> of the joint torque; the "
          "gear's own check (gear.average_torque) takes it of the flange torque, without the "
          "input side's N&sup2; J q̈, and with the gear's life exponent. Holding |G| is what a "
          "brake must hold.</p>\n",
          r->arm->peak_power, r->arm->peak_power_time, r->arm->energy_used,
          -r->arm->energy_returned);

  write_train_html(f, r);
  if (R->in->stop) write_stop_html(f, m, R->in->stop, r->margin);

  if (r->selection && r->catalog) {
    const ts_selection* sel = r->selection;
    fputs("<h2>Selected actuators</h2>\n", f);
    fprintf(f, "<div class=\"verdict %s\">%s</div>\n", sel->all_fit ? "pass" : "fail",
            sel->all_fit ? "every joint has an actuator that holds, re-checked with all of them "
                           "in the model"
                         : "no selection holds every limit");
    fputs(
        "<table><tr><th>joint</th><th>actuator</th><th>mass</th><th>peak use</th>"
        "<th>RMS use</th><th>speed use</th><th>holds</th><th>runner-up</th></tr>\n",
        f);
    for (int i = 0; i < m->n; i++) {
      const ts_select_joint* s = &sel->joint[i];
      fputs("<tr><td>", f);
      html_text(f, m->joints[i].name);
      fputs("</td><td>", f);
      if (s->best < 0) {
        fputs(
            "none of this type</td><td></td><td></td><td></td><td></td><td>no</td><td></td>"
            "</tr>\n",
            f);
        continue;
      }
      const ts_catalog_entry* ce = &r->catalog->entries[s->best];
      double lim[3] = {ce->peak, ce->continuous, ce->max_speed};
      html_text(f, ce->name);
      fprintf(f, "</td><td>%.3g kg</td>", ce->mass);
      for (int k = 0; k < 3; k++) {
        fprintf(f, "<td class=\"%s\">%s</td>", util_class(s->value[k] / lim[k], r->margin),
                pct(a, sizeof a, s->value[k] / lim[k]));
      }
      if (s->entry >= 0) {
        fputs("<td>yes</td>", f);
      } else {
        fprintf(f, "<td class=\"bad\">no: %s needs %.4g, has %.4g</td>", ts_limit_name(s->binding),
                s->need, s->have);
      }
      fputs("<td>", f);
      if (s->runner_up >= 0) {
        const ts_catalog_entry* ru = &r->catalog->entries[s->runner_up];
        html_text(f, ru->name);
        fprintf(f, " (%.3g kg)", ru->mass);
      } else {
        fputs("-", f);
      }
      fputs("</td></tr>\n", f);
    }
    fputs(
        "</table>\n<p class=\"note\">Chosen from the tip to the base: each actuator's mass "
        "rides on the link before it, and its rotor inertia adds N&sup2; Jm q̈ to its own "
        "joint.</p>\n",
        f);
  }

  fputs("<h2>Joints</h2>\n", f);
  for (int i = 0; i < m->n; i++) {
    fputs("<h3>", f);
    html_text(f, m->joints[i].name);
    fputs("</h3>\n", f);
    if ((*st = plot_joint(R, f, i)) != TS_OK) return;
  }
  fputs(
      "<p class=\"note\">τ = M(q) q̈ + C(q, q̇) q̇ + G(q) + N&sup2; Jm q̈ + b q̇ + tc sign(q̇) + "
      "k (q - q<sub>rest</sub>), evaluated at every sample.</p>\n</main></body></html>\n",
      f);
}

// q() with a plain space, for Markdown
static const char* qm(char* b, size_t sz, double v, const char* unit) {
  if (!isfinite(v)) {
    snprintf(b, sz, "n/a");
  } else {
    snprintf(b, sz, "%.4g%s%s", fabs(v) < 1e-9 ? 0.0 : v, unit[0] ? " " : "", unit);
  }
  return b;
}

static void write_md(rep* R, FILE* f) {
  const ts_model* m = R->m;
  const ts_check_result* r = R->r;
  char a[64], b[64], c2[64], d[64];
  fprintf(f, "# Actuator sizing: %s\n\n", m->name);
  {
    char when[64];
    report_date(when, sizeof when);
    fprintf(f, "Project %s, written %s, torquesize %s.\n\n", m->name, when, ts_version());
    const char* items[8];
    char buf[8][400];
    int na = assumptions(R, items, buf);
    fputs("Assumptions:\n\n", f);
    for (int k = 0; k < na; k++) fprintf(f, "- %s\n", items[k]);
    fputs("\n", f);
  }
  fprintf(f,
          "Model `%s`, trajectory `%s`: %zu samples over %.4g s at speed factor %g; %s "
          "dynamics; margin %g; torquesize %s.\n\n",
          R->in->model_path, R->in->traj_path, r->arm->samples, r->arm->duration, r->speed,
          r->method == TS_METHOD_RNE ? "Newton-Euler" : "Lagrange-Euler", r->margin, ts_version());
  char src[768];
  limits_source(m, 1, src, sizeof src);
  if (src[0]) fprintf(f, "Limits: %s.\n\n", src);
  budget_sentence(r, src, sizeof src);
  if (src[0]) fprintf(f, "%s\n\n", src);
  fprintf(f, "**%s**\n\n",
          !ts_check_limit_count(r->check, m->n)
              ? "NO LIMITS: the model sets none, so nothing was checked"
          : r->pass ? "PASS: every limit holds"
                    : "FAIL: a limit is exceeded");
  if (!isnan(r->max_speed_factor)) {
    fprintf(f,
            "Fastest: every limit holds up to %.4g times the speed (%s); a cycle of %.4g s "
            "(from %.4g s); then %s binds.\n\n",
            round_down(r->max_speed_factor, 4),
            r->speed_rule == TS_SPEED_KEEP_DWELLS ? "of the motion, the dwells kept"
                                                  : "of every sample, the dwells scaled too",
            r->max_speed_cycle, r->search_duration, r->binding ? r->binding : "");
  }
  // the selection, as the HTML has it
  const ts_parts_selection* ps = R->in->parts_sel;
  if (ps && R->in->parts) {
    const ts_parts* P = R->in->parts;
    fprintf(f, "## Selected drive trains\n\n%s. From %s.\n\n",
            ps->all_fit ? "A gear and a motor for every joint, re-checked with all of them"
                        : "No pair passes at some joint: the closest is shown",
            R->in->parts_source ? R->in->parts_source : "");
    fputs(
        "| joint | gear | motor | binding limit | use | headroom | mass | runner-up |\n"
        "| --- | --- | --- | --- | ---: | --- | ---: | --- |\n",
        f);
    for (int i = 0; i < m->n; i++) {
      const ts_parts_choice* c = &ps->joint[i];
      if (c->gear < 0) {
        fprintf(f, "| %s | - | - | - | - | - | - | - |\n", m->joints[i].name);
        continue;
      }
      char h[96];
      headroom(r, i, h, sizeof h);
      const ts_joint_check* jc = &r->check[i];
      fprintf(f, "| %s | %s (%g:1) | %s | %s | %s | %s | %s | ", m->joints[i].name,
              P->gears[c->gear].name, P->gears[c->gear].gear.ratio, P->motors[c->motor].name,
              jc->binding < TS_LIMIT_COUNT ? ts_limit_name(jc->binding) : "-",
              pct(a, sizeof a, jc->max_util), h, qm(b, sizeof b, c->mass, "kg"));
      if (c->runner_gear >= 0) {
        fprintf(f, "%s + %s |\n", P->gears[c->runner_gear].name, P->motors[c->runner_motor].name);
      } else {
        fputs("- |\n", f);
      }
    }
    const ts_check_result* ic = R->in->input_check;
    if (ic) {
      fprintf(f,
              "\n### The input model as given\n\n%s.\n\n| joint | binding limit (input model) | "
              "use | peak abs(tau) | RMS |\n| --- | --- | ---: | ---: | ---: |\n",
              ic->pass ? "Its own limits hold" : "Its own limits do not hold");
      for (int i = 0; i < m->n; i++) {
        const ts_joint_check* c = &ic->check[i];
        fprintf(f, "| %s | %s | %s | %s | %s |\n", m->joints[i].name,
                c->binding < TS_LIMIT_COUNT ? ts_limit_name(c->binding) : "no limit",
                pct(a, sizeof a, c->max_util),
                qm(b, sizeof b, ic->joint[i].peak, effort_unit(&m->joints[i])),
                qm(c2, sizeof c2, ic->joint[i].rms, effort_unit(&m->joints[i])));
      }
    }
    fputs("\n", f);
  }
  // the model
  fputs(
      "## Model\n\n| joint | type | segment | link mass | carried actuator | gear ratio | "
      "N^2 Jm | peak limit | continuous | max speed |\n| --- | --- | ---: | ---: | ---: | "
      "---: | ---: | ---: | ---: | ---: |\n",
      f);
  for (int i = 0; i < m->n; i++) {
    const ts_joint* j = &m->joints[i];
    const ts_actuator* ac = &j->act;
    char e1[64], e2[64], e3[64], e4[64], e5[64];
    fprintf(f, "| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |\n", j->name,
            j->type == TS_JOINT_PRISMATIC ? "prismatic" : "revolute",
            qm(a, sizeof a, j->dv.length, "m"), qm(b, sizeof b, j->dv.link.mass, "kg"),
            qm(c2, sizeof c2, i + 1 < m->n ? ts_joint_carried_mass(&m->joints[i + 1]) : 0, "kg"),
            ac->has_gear_ratio ? qm(d, sizeof d, ac->gear_ratio, "") : "-",
            qm(e1, sizeof e1, ac->gear_ratio * ac->gear_ratio * ac->rotor_inertia, "kg m^2"),
            qm(e2, sizeof e2, ac->peak, effort_unit(j)),
            qm(e3, sizeof e3, ac->continuous, effort_unit(j)),
            qm(e4, sizeof e4, ac->max_speed, speed_unit(j)));
    (void)e5;
  }
  char geo[2048];
  if (link_geometry(geo, sizeof geo, m)) fprintf(f, "\n%s\n", geo);
  fputs("\n## Utilisation\n\n", f);
  fputs(
      "| joint | peak abs(tau) | at t (s) | from | RMS | max abs(qd) | peak use | RMS use | "
      "speed use | envelope use |\n| --- | ---: | ---: | --- | ---: | ---: | ---: | ---: | "
      "---: | ---: |\n",
      f);
  for (int i = 0; i < m->n; i++) {
    const ts_joint* j = &m->joints[i];
    const ts_joint_metrics* jm = &r->joint[i];
    const ts_joint_check* c = &r->check[i];
    fprintf(f, "| %s | %s | %.3f | %s | %s | %s |", j->name,
            qm(a, sizeof a, jm->peak, effort_unit(j)), jm->peak_time, ts_term_name(jm->peak_term),
            qm(b, sizeof b, jm->rms, effort_unit(j)),
            qm(c2, sizeof c2, jm->max_speed, speed_unit(j)));
    for (int k = 0; k < TS_LIMIT_LUMPED; k++) fprintf(f, " %s |", pct(d, sizeof d, c->util[k]));
    fputs("\n", f);
  }
  // for the drive train, as the HTML has it
  fputs(
      "\n## For the drive train\n\n| joint | holding abs(G) | cubic mean | mean abs(qd) | "
      "peak power | energy returned | load / rotor inertia | motor peak | motor RMS |\n"
      "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n",
      f);
  for (int i = 0; i < m->n; i++) {
    const ts_joint* j = &m->joints[i];
    const ts_joint_metrics* jm = &r->joint[i];
    char e1[64], e2[64], e3[64], e4[64], e5[64];
    fprintf(f, "| %s | %s | %s | %s | %s | %s | %s | %s | %s |\n", j->name,
            qm(a, sizeof a, jm->gravity_peak, effort_unit(j)),
            qm(b, sizeof b, jm->cubic_mean, effort_unit(j)),
            qm(c2, sizeof c2, jm->mean_speed, speed_unit(j)), qm(d, sizeof d, jm->peak_power, "W"),
            qm(e1, sizeof e1, jm->energy_returned, "J"), qm(e2, sizeof e2, jm->inertia_ratio, ""),
            qm(e3, sizeof e3, jm->motor_peak, "N m"), qm(e4, sizeof e4, jm->motor_rms, "N m"));
    (void)e5;
  }
  fprintf(f,
          "\nWhole arm: peak power %.4g W at t = %.3f s; per cycle %.4g J drawn, %.4g J "
          "returned.\n",
          r->arm->peak_power, r->arm->peak_power_time, r->arm->energy_used,
          r->arm->energy_returned);
  int trains = 0;
  for (int i = 0; i < m->n; i++) trains |= r->joint[i].train.has;
  if (trains) {
    fputs(
        "\n## Drive-train checks\n\n| joint | part.limit | value | limit | use |\n"
        "| --- | --- | ---: | ---: | ---: |\n",
        f);
    for (int i = 0; i < m->n; i++) {
      const ts_joint* j = &m->joints[i];
      const ts_joint_check* c = &r->check[i];
      if (!r->joint[i].train.has) continue;
      for (int k = TS_LIMIT_LUMPED; k < TS_LIMIT_COUNT; k++) {
        if (!ts_limit_applies(j, (ts_limit)k) || isnan(c->limit[k])) continue;
        char va[48], vb[48];
        const char* sa = train_value(va, sizeof va, c->value[k], (ts_limit)k, j);
        const char* sb = train_value(vb, sizeof vb, c->limit[k], (ts_limit)k, j);
        fprintf(f, "| %s | %s | %s | %s%s | %s |\n", j->name, ts_limit_name((ts_limit)k),
                strcmp(sa, "&ndash;") == 0 ? "-" : sa, k == TS_LIMIT_GEAR_LIFE ? ">= " : "",
                strcmp(sb, "&ndash;") == 0 ? "-" : sb, pct(d, sizeof d, c->util[k]));
      }
    }
  }
  if (R->in->stop) {
    const ts_stop_summary* s = R->in->stop;
    fprintf(f,
            "\n## Emergency stops\n\nCategory %d, from %zu of the %zu samples; RK4 at %g ms (at "
            "half the step the worst figures change by %.2g %%): %s.\n\n"
            "| joint | stopping time | from t | stopping distance | from t | gear torque | at +t | "
            "from t | momentary peak | use |\n"
            "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n",
            (int)s->opt.category, s->starts, s->samples, 1e3 * s->opt.h, 100 * s->error,
            ts_stop_pass(m, s, r->margin) ? "PASS" : "FAIL");
    for (int i = 0; i < m->n; i++) {
      const ts_joint* j = &m->joints[i];
      const ts_stop_worst* w = &s->worst[i];
      double lim = ts_stop_gear_limit(j);
      char ta[48], da[48], fa[48], la[48];
      fprintf(f, "| %s | %s | %.3f s | %s | %.3f s | %s | %.3f s | %.3f s | %s | %s |\n", j->name,
              qm(ta, sizeof ta, w->time.time, "s"), s->t[w->time_sample],
              qm(da, sizeof da, w->distance.distance, j->type == TS_JOINT_REVOLUTE ? "rad" : "m"),
              s->t[w->distance_sample], qm(fa, sizeof fa, w->flange.flange, effort_unit(j)),
              w->flange.flange_time, s->t[w->flange_sample],
              isfinite(lim) ? qm(la, sizeof la, lim, effort_unit(j)) : "-",
              isfinite(lim) ? pct(d, sizeof d, w->flange.flange / lim) : "-");
    }
  }
  if (r->selection && r->catalog) {
    const ts_selection* sel = r->selection;
    fprintf(
        f,
        "\n## Selected actuators\n\n%s\n\n| joint | actuator | mass (kg) | holds | runner-up |\n"
        "| --- | --- | ---: | --- | --- |\n",
        sel->all_fit ? "Every joint holds, re-checked with all of them in the model."
                     : "No selection holds every limit.");
    for (int i = 0; i < m->n; i++) {
      const ts_select_joint* s = &sel->joint[i];
      if (s->best < 0) {
        fprintf(f, "| %s | none of this type | | no | |\n", m->joints[i].name);
        continue;
      }
      const ts_catalog_entry* ce = &r->catalog->entries[s->best];
      fprintf(f, "| %s | %s | %.3g | %s | %s |\n", m->joints[i].name, ce->name, ce->mass,
              s->entry >= 0 ? "yes" : "no",
              s->runner_up >= 0 ? r->catalog->entries[s->runner_up].name : "-");
    }
  }
  fputs("\nThe plots are in report.html.\n", f);
}

//------------------------------------------------------------------------------------------------
// Files
//------------------------------------------------------------------------------------------------

// remove the staging folder and everything in it
static void remove_stage(const char* stage) {
  DIR* d = opendir(stage);
  if (d) {
    for (struct dirent* e; (e = readdir(d));) {
      if (strcmp(e->d_name, ".") == 0 || strcmp(e->d_name, "..") == 0) continue;
      char p[PATH_MAX_LEN];
      snprintf(p, sizeof p, "%s/%s", stage, e->d_name);
      unlink(p);
    }
    closedir(d);
  }
  rmdir(stage);
}

ts_status ts_report_write(const char* dir, const ts_report_input* in, char* err, size_t err_sz) {
  rep R;
  memset(&R, 0, sizeof R);
  if (err && err_sz) err[0] = '\0';
  R.in = in;
  R.r = in->check;
  R.m = in->check->m;
  R.err = err;
  R.err_sz = err_sz;
  R.dir = dir;
  struct stat sb;
  if (stat(dir, &sb) != 0) {
    if (mkdir(dir, 0777) != 0) {
      return fail(&R, TS_ERR_IO, "cannot create the folder: %s", strerror(errno));
    }
  } else if (!S_ISDIR(sb.st_mode)) {
    return fail(&R, TS_ERR_IO, "exists and is not a folder");
  }
  snprintf(R.stage, sizeof R.stage, "%s/.torquesize-XXXXXX", dir);
  if (!mkdtemp(R.stage)) return fail(&R, TS_ERR_IO, "cannot write in it: %s", strerror(errno));
  R.buf = malloc((2 + TS_TERM_COUNT) * in->traj->ns * sizeof(double));
  ts_status st = R.buf ? TS_OK : fail(&R, TS_ERR_NOMEM, "out of memory");

  static const char* names[3] = {"report.html", "report.md", "report.json"};
  char staged[3][PATH_MAX_LEN];
  for (int k = 0; k < 3 && st == TS_OK; k++) {
    snprintf(staged[k], sizeof staged[k], "%s/%s", R.stage, names[k]);
    FILE* f = fopen(staged[k], "w");
    if (!f) {
      st = fail(&R, TS_ERR_IO, "cannot write %s: %s", names[k], strerror(errno));
      break;
    }
    if (k == 0) write_html(&R, f, &st);
    if (k == 1) write_md(&R, f);
    ts_check_cases cases = {NULL, NULL, in->stop};
    if (k == 2 && ts_report_write_json_cases(f, R.r, in->stop ? &cases : NULL) != TS_OK) {
      st = TS_ERR_IO;
    }
    // a full disk shows up at the flush: keep the first reason
    int e = ferror(f) ? (errno ? errno : EIO) : 0;
    if (fflush(f) != 0 && !e) e = errno ? errno : EIO;
    if (fclose(f) != 0 && !e) e = errno ? errno : EIO;
    if (e && st == TS_OK) st = TS_ERR_IO;
    if (st == TS_ERR_IO && err && !err[0])
      fail(&R, st, "cannot write %s: %s", names[k], strerror(e ? e : EIO));
  }
  // all three are complete: move them into place (same folder, so each rename is atomic)
  for (int k = 0; k < 3 && st == TS_OK; k++) {
    char final[PATH_MAX_LEN];
    snprintf(final, sizeof final, "%s/%s", dir, names[k]);
    if (rename(staged[k], final) != 0) {
      st = fail(&R, TS_ERR_IO, "cannot write %s: %s", names[k], strerror(errno));
    }
  }
  remove_stage(R.stage);
  free(R.buf);
  return st;
}
