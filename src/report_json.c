// torquesize: check results as JSON and JUnit XML.
#include <math.h>
#include <stdint.h>
#include <string.h>

#include "text_util.h"
#include "torquesize/report.h"

// a number, or null when it is not finite
static void num(FILE* f, double x) {
  char b[32];
  if (isfinite(x)) {
    fputs(ts_fmt_shortest(b, x), f);
  } else {
    fputs("null", f);
  }
}

static void key_num(FILE* f, const char* key, double x, const char* sep) {
  fprintf(f, "\"%s\": ", key);
  num(f, x);
  fputs(sep, f);
}

// a joint's drive train: its stations' metrics and every check of its parts
static void write_train(FILE* f, const ts_joint* j, const ts_joint_metrics* jm,
                        const ts_joint_check* c) {
  const ts_train_metrics* d = &jm->train;
  fputs("\"drive_train\": {", f);
  key_num(f, "flange_peak", d->flange_peak, ", ");
  key_num(f, "flange_peak_time", d->flange_peak_time, ", ");
  key_num(f, "torque_av", d->torque_av, ", ");
  key_num(f, "input_speed_av", d->input_speed_av, ", ");
  key_num(f, "input_speed_max", d->input_speed_max, ",\n       ");
  key_num(f, "life", d->life, ", ");
  key_num(f, "tilting_peak", d->tilting_peak, ", ");
  key_num(f, "tilting_time", d->tilting_time, ", ");
  key_num(f, "axial_peak", d->axial_peak, ", ");
  key_num(f, "radial_peak", d->radial_peak, ",\n       ");
  key_num(f, "motor_peak", d->motor_peak, ", ");
  key_num(f, "motor_rms", d->motor_rms, ", ");
  key_num(f, "current_peak", d->current_peak, ", ");
  key_num(f, "current_rms", d->current_rms, ", ");
  key_num(f, "voltage_peak", d->voltage_peak, ", ");
  key_num(f, "voltage_peak_time", d->voltage_peak_time, ",\n       ");
  key_num(f, "winding_max", d->winding_max, ", ");
  key_num(f, "winding_start", d->winding_start, ", ");
  key_num(f, "settle_time", d->settle_time, ", ");
  key_num(f, "copper_loss_av", d->copper_loss_av, ", ");
  key_num(f, "energy_used", d->energy_used, ", ");
  key_num(f, "energy_returned", d->energy_returned, ",\n       ");
  fputs("\"checks\": {", f);
  int first = 1;
  for (int k = TS_LIMIT_LUMPED; k < TS_LIMIT_COUNT; k++) {
    if (!ts_limit_applies(j, (ts_limit)k)) continue;
    fprintf(f, "%s\n         \"%s\": {", first ? "" : ",", ts_limit_name((ts_limit)k));
    first = 0;
    key_num(f, "value", c->value[k], ", ");
    key_num(f, "limit", c->limit[k], ", ");
    fprintf(f, "\"unit\": \"%s\", ", ts_limit_unit((ts_limit)k, j->type));
    key_num(f, "utilization", c->util[k], ", ");
    if (isnan(c->limit[k])) {
      fputs("\"pass\": null}", f);
    } else {
      fprintf(f, "\"pass\": %s}", c->pass[k] ? "true" : "false");
    }
  }
  fputs("}},\n     ", f);
}

// the gear and motor chosen per joint, with what they leave unchecked
static void write_parts(FILE* f, const ts_check_result* r) {
  const ts_parts_selection* sel = r->parts_sel;
  const ts_parts* P = r->parts;
  fprintf(f,
          "  \"parts_selection\": {\"all_fit\": %s, \"passes\": %d, \"units\": {\"mass\": "
          "\"kg\"}, \"joints\": [\n",
          sel->all_fit ? "true" : "false", sel->passes);
  for (int i = 0; i < r->m->n; i++) {
    const ts_parts_choice* c = &sel->joint[i];
    fputs("    {\"name\": ", f);
    ts_json_string(f, r->m->joints[i].name);
    fputs(", \"gear\": ", f);
    if (c->gear >= 0)
      ts_json_string(f, P->gears[c->gear].name);
    else
      fputs("null", f);
    fputs(", \"motor\": ", f);
    if (c->gear >= 0)
      ts_json_string(f, P->motors[c->motor].name);
    else
      fputs("null", f);
    fprintf(f, ", \"fits\": %s, ", c->fits ? "true" : "false");
    key_num(f, "utilization", c->max_util, ", ");
    fputs("\"binding\": ", f);
    if (c->binding < TS_LIMIT_COUNT)
      ts_json_string(f, ts_limit_name(c->binding));
    else
      fputs("null", f);
    fputs(", ", f);
    key_num(f, "mass", c->mass, ", ");
    fprintf(f, "\"mass_unknown\": %s, \"runner_up\": ", c->mass_unknown ? "true" : "false");
    if (c->runner_gear >= 0) {
      fputs("{\"gear\": ", f);
      ts_json_string(f, P->gears[c->runner_gear].name);
      fputs(", \"motor\": ", f);
      ts_json_string(f, P->motors[c->runner_motor].name);
      fputs("}", f);
    } else {
      fputs("null", f);
    }
    fputs(", \"unchecked\": [", f);
    int first = 1;
    for (int k = 0; k < TS_LIMIT_COUNT; k++) {
      if (!(c->unchecked & (1u << k))) continue;
      fputs(first ? "" : ", ", f);
      first = 0;
      ts_json_string(f, ts_limit_name((ts_limit)k));
    }
    fprintf(f, "]}%s\n", i + 1 < r->m->n ? "," : "");
  }
  fputs("  ]},\n", f);
}

// check --worst: the worst holding torque of each joint and its limits
static void write_worst(FILE* f, const ts_model* m, const ts_check_cases* w) {
  static const char* const keys[TS_WORST_LIMIT_COUNT] = {"peak", "gear_peak", "brake"};
  fputs("  \"worst_holding\": [\n", f);
  for (int i = 0; i < m->n; i++) {
    const ts_worst_joint* h = &w->joint[i];
    const ts_worst_check* c = &w->check[i];
    fputs("    {\"name\": ", f);
    ts_json_string(f, m->joints[i].name);
    fprintf(f, ", \"unit\": \"%s\", ", ts_joint_effort_unit(m->joints[i].type));
    key_num(f, "value", h->value, ", ");
    key_num(f, "tau", h->tau, ", \"q\": [");
    for (int k = 0; k < m->n; k++) {
      num(f, h->q[k]);
      if (k + 1 < m->n) fputs(", ", f);
    }
    fprintf(f, "], \"method\": \"%s\",\n     \"limits\": {", ts_worst_method_name(h->method));
    for (int k = 0; k < TS_WORST_LIMIT_COUNT; k++) {
      key_num(f, keys[k], c->limit[k], k + 1 < TS_WORST_LIMIT_COUNT ? ", " : "}, ");
    }
    fputs("\"utilization\": {", f);
    for (int k = 0; k < TS_WORST_LIMIT_COUNT; k++) {
      key_num(f, keys[k], c->util[k], k + 1 < TS_WORST_LIMIT_COUNT ? ", " : "}, ");
    }
    fprintf(f, "\"pass\": %s}%s\n", c->ok ? "true" : "false", i + 1 < m->n ? "," : "");
  }
  fputs("  ],\n", f);
}

void ts_report_write_stop_members(FILE* f, const ts_model* m, const ts_stop_summary* s,
                                  double margin, const char* in) {
  fprintf(f, "%s\"category\": %d,\n%s\"samples\": %zu,\n%s\"starts\": %zu,\n%s", in,
          (int)s->opt.category, in, s->samples, in, s->starts, in);
  key_num(f, "step", s->opt.h, ",\n");
  fputs(in, f);
  key_num(f, "engage_time_assumed", s->opt.engage_time, ",\n");
  fputs(in, f);
  key_num(f, "error", s->error, ",\n");
  fprintf(f, "%s\"held\": %s,\n%s\"failed\": ", in, s->failed_sample == SIZE_MAX ? "true" : "false",
          in);
  if (s->failed_sample == SIZE_MAX) {
    fputs("null", f);
  } else {
    fputs("{", f);
    key_num(f, "start_time", s->t[s->failed_sample], ", ");
    fprintf(f, "\"end\": \"%s\", \"joint\": ", ts_stop_end_name(s->failed_end));
    if (s->failed_joint >= 0) {
      ts_json_string(f, m->joints[s->failed_joint].name);
    } else {
      fputs("null", f);
    }
    fputs(", ", f);
    key_num(f, "time", s->failed_time, "}");
  }
  fprintf(f, ",\n%s\"pass\": %s,\n%s\"joints\": [\n", in,
          ts_stop_pass(m, s, margin) ? "true" : "false", in);
  for (int j = 0; j < m->n; j++) {
    const ts_joint* jt = &m->joints[j];
    const ts_stop_worst* w = &s->worst[j];
    double lim = ts_stop_gear_limit(jt), use = w->flange.flange / lim;
    fprintf(f, "%s  {\"name\": ", in);
    ts_json_string(f, jt->name);
    fprintf(f, ", \"unit\": \"%s\", ", ts_joint_effort_unit(jt->type));
    key_num(f, "stop_time", w->time.time, ", ");
    key_num(f, "stop_time_from", s->t[w->time_sample], ", ");
    key_num(f, "distance", w->distance.distance, ", ");
    key_num(f, "distance_from", s->t[w->distance_sample], ",\n");
    fprintf(f, "%s   ", in);
    key_num(f, "flange", w->flange.flange, ", ");
    key_num(f, "flange_at", w->flange.flange_time, ", ");
    key_num(f, "flange_from", s->t[w->flange_sample], ", ");
    key_num(f, "momentary_peak", lim, ", ");
    key_num(f, "utilization", use, ", ");
    fprintf(f, "\"pass\": %s}%s\n",
            ts_stop_gear_ok(jt, w->flange.flange, margin) ? "true" : "false",
            j + 1 < m->n ? "," : "");
  }
  fprintf(f, "%s]\n", in);
}

ts_status ts_report_write_json(FILE* f, const ts_check_result* r) {
  return ts_report_write_json_cases(f, r, NULL);
}

ts_status ts_report_write_json_cases(FILE* f, const ts_check_result* r, const ts_check_cases* w) {
  const ts_model* m = r->m;
  fputs("{\n  \"model\": ", f);
  ts_json_string(f, m->name);
  fprintf(f, ",\n  \"method\": \"%s\",\n", ts_method_name(r->method));
  fprintf(f, "  \"trajectory\": {\"samples\": %zu, ", r->arm->samples);
  key_num(f, "duration", r->arm->duration, ", ");
  key_num(f, "speed", r->speed, "},\n  ");
  key_num(f, "margin", r->margin, ",\n");
  fprintf(f, "  \"pass\": %s,\n", r->pass ? "true" : "false");
  // where the limits came from, for a URDF model and an actuator overlay
  if (m->effort_as != TS_EFFORT_NONE) {
    fprintf(f, "  \"effort_as\": \"%s\",\n",
            m->effort_as == TS_EFFORT_CONTINUOUS ? "continuous" : "peak");
  }
  if (m->overlay) {
    fputs("  \"actuators\": ", f);
    ts_json_string(f, m->overlay);
    fputs(",\n", f);
  }
  if (r->parts && r->parts_sel) write_parts(f, r);
  if (r->budget) {
    fputs("  \"budget\": {\"source\": ", f);
    ts_json_string(f, r->budget->source ? r->budget->source : "");
    fputs(", ", f);
    key_num(f, "life", r->budget->life, ", ");
    key_num(f, "ambient", ts_budget_ambient(r->budget), "},\n");
  }
  if (!isnan(r->max_speed_factor)) {
    fputs("  ", f);
    key_num(f, "max_speed_factor", r->max_speed_factor, ",\n");
    fputs("  \"binding\": ", f);
    ts_json_string(f, r->binding ? r->binding : "");
    fputs(",\n", f);
    // how the factor runs the cycle faster, and the cycle it makes
    fprintf(f, "  \"speed_rule\": \"%s\",\n  ", ts_speed_rule_name(r->speed_rule));
    key_num(f, "max_speed_cycle_time", r->max_speed_cycle, ",\n  ");
    key_num(f, "search_cycle_time", r->search_duration, ",\n  ");
    key_num(f, "dwell_time", r->dwell_time, ",\n");
  }
  fputs("  \"arm\": {", f);
  key_num(f, "peak_power", r->arm->peak_power, ", ");
  key_num(f, "peak_power_time", r->arm->peak_power_time, ", ");
  key_num(f, "energy_returned", r->arm->energy_returned, ", ");
  key_num(f, "energy_used", r->arm->energy_used, ", ");
  key_num(f, "regen_peak", r->arm->regen_peak, ", ");
  key_num(f, "bus_absorb", r->arm->bus_absorb, ", ");
  key_num(f, "braking_energy", r->arm->braking_energy, ", ");
  key_num(f, "braking_peak", r->arm->braking_peak, "},\n");
  if (r->selection && r->catalog) {
    const ts_selection* sel = r->selection;
    fprintf(f, "  \"selection\": {\"all_fit\": %s, \"passes\": %d, \"joints\": [\n",
            sel->all_fit ? "true" : "false", sel->passes);
    for (int i = 0; i < m->n; i++) {
      const ts_select_joint* s = &sel->joint[i];
      fputs("    {\"name\": ", f);
      ts_json_string(f, m->joints[i].name);
      fputs(", \"actuator\": ", f);
      if (s->best >= 0) {
        ts_json_string(f, r->catalog->entries[s->best].name);
      } else {
        fputs("null", f);
      }
      fprintf(f, ", \"holds\": %s, ", s->entry >= 0 ? "true" : "false");
      key_num(f, "mass", s->best >= 0 ? r->catalog->entries[s->best].mass : NAN, ", ");
      if (s->best >= 0) {
        fprintf(f, "\"binding\": \"%s\", ", ts_limit_name(s->binding));
      } else {
        fputs("\"binding\": null, ", f);
      }
      key_num(f, "need", s->best >= 0 ? s->need : NAN, ", ");
      key_num(f, "have", s->best >= 0 ? s->have : NAN, "}");
      fputs(i + 1 < m->n ? ",\n" : "\n", f);
    }
    fputs("  ]},\n", f);
  }
  if (w && w->check) write_worst(f, m, w);
  if (w && w->stop) {
    fputs("  \"stop\": {\n", f);
    ts_report_write_stop_members(f, m, w->stop, r->margin, "    ");
    fputs("  },\n", f);
  }
  fputs("  \"joints\": [\n", f);
  for (int i = 0; i < m->n; i++) {
    const ts_joint* j = &m->joints[i];
    const ts_joint_metrics* jm = &r->joint[i];
    const ts_joint_check* c = &r->check[i];
    fputs("    {\"name\": ", f);
    ts_json_string(f, j->name);
    fprintf(f, ", \"type\": \"%s\", \"unit\": \"%s\",\n     ",
            j->type == TS_JOINT_PRISMATIC ? "prismatic" : "revolute",
            ts_joint_effort_unit(j->type));
    key_num(f, "peak", jm->peak, ", ");
    key_num(f, "peak_time", jm->peak_time, ", ");
    fprintf(f, "\"peak_term\": \"%s\", ", ts_term_name(jm->peak_term));
    key_num(f, "rms", jm->rms, ", ");
    key_num(f, "max_speed", jm->max_speed, ",\n     ");
    key_num(f, "peak_power", jm->peak_power, ", ");
    key_num(f, "gravity_peak", jm->gravity_peak, ", ");
    key_num(f, "cubic_mean", jm->cubic_mean, ", ");
    key_num(f, "mean_speed", jm->mean_speed, ",\n     ");
    fputs("\"envelope\": {", f);
    key_num(f, "utilization", jm->envelope_util, ", ");
    key_num(f, "time", jm->envelope_time, ", ");
    key_num(f, "speed", jm->envelope_speed, ", ");
    key_num(f, "torque", jm->envelope_torque, "},\n     ");
    key_num(f, "inertia_ratio", jm->inertia_ratio, ", ");
    key_num(f, "motor_peak", jm->motor_peak, ", ");
    key_num(f, "motor_rms", jm->motor_rms, ", ");
    key_num(f, "energy_returned", jm->energy_returned, ",\n     ");
    fputs("\"limits\": {", f);
    key_num(f, "peak", c->limit[TS_LIMIT_PEAK], ", ");
    key_num(f, "continuous", c->limit[TS_LIMIT_CONTINUOUS], ", ");
    key_num(f, "max_speed", c->limit[TS_LIMIT_SPEED], "},\n     ");
    fputs("\"utilization\": {", f);
    key_num(f, "peak", c->util[TS_LIMIT_PEAK], ", ");
    key_num(f, "continuous", c->util[TS_LIMIT_CONTINUOUS], ", ");
    key_num(f, "speed", c->util[TS_LIMIT_SPEED], ", ");
    key_num(f, "envelope", c->util[TS_LIMIT_ENVELOPE], "");
    for (int k = TS_LIMIT_LUMPED; k < TS_LIMIT_COUNT; k++) {
      if (!ts_limit_applies(j, (ts_limit)k)) continue;
      fputs(", ", f);
      key_num(f, ts_limit_name((ts_limit)k), c->util[k], "");
    }
    fputs("},\n     ", f);
    if (jm->train.has) write_train(f, j, jm, c);
    fputs("\"binding\": ", f);
    if (c->binding < TS_LIMIT_COUNT) {
      fprintf(f, "\"%s\"", ts_limit_name(c->binding));
    } else {
      fputs("null", f);
    }
    fprintf(f, ", \"pass\": %s}%s\n", c->ok ? "true" : "false", i + 1 < m->n ? "," : "");
  }
  fputs("  ]\n}\n", f);
  return ferror(f) ? TS_ERR_IO : TS_OK;
}

ts_status ts_report_write_junit(FILE* f, const ts_check_result* r) {
  return ts_report_write_junit_cases(f, r, NULL);
}

ts_status ts_report_write_junit_cases(FILE* f, const ts_check_result* r, const ts_check_cases* w) {
  const ts_model* m = r->m;
  int tests = 0, failures = 0, skipped = 0;
  const ts_stop_summary* sp = w ? w->stop : NULL;
  if (sp) {
    tests += 1 + m->n;
    failures += sp->failed_sample != SIZE_MAX;
    for (int i = 0; i < m->n; i++) {
      double lim = ts_stop_gear_limit(&m->joints[i]);
      if (isnan(lim)) {
        skipped++;
      } else if (!ts_stop_gear_ok(&m->joints[i], sp->worst[i].flange.flange, r->margin)) {
        failures++;
      }
    }
  }
  for (int i = 0; w && w->check && i < m->n; i++) {
    for (int k = 0; k < TS_WORST_LIMIT_COUNT; k++) {
      tests++;
      if (isnan(w->check[i].limit[k])) {
        skipped++;
      } else if (!w->check[i].pass[k]) {
        failures++;
      }
    }
  }
  for (int i = 0; i < m->n; i++) {
    for (int k = 0; k < TS_LIMIT_COUNT; k++) {
      if (!ts_limit_applies(&m->joints[i], (ts_limit)k)) continue;
      tests++;
      if (isnan(r->check[i].limit[k])) {
        skipped++;
      } else if (!r->check[i].pass[k]) {
        failures++;
      }
    }
  }
  fputs("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n", f);
  fprintf(f, "<testsuites tests=\"%d\" failures=\"%d\" errors=\"0\" skipped=\"%d\">\n", tests,
          failures, skipped);
  fputs("  <testsuite name=\"torquesize check ", f);
  ts_xml_text(f, m->name);
  fprintf(f, "\" tests=\"%d\" failures=\"%d\" errors=\"0\" skipped=\"%d\">\n", tests, failures,
          skipped);
  static const char* units_speed[2] = {"rad/s", "m/s"};
  for (int i = 0; i < m->n; i++) {
    const ts_joint* j = &m->joints[i];
    const ts_joint_check* c = &r->check[i];
    for (int k = 0; k < TS_LIMIT_COUNT; k++) {
      if (!ts_limit_applies(j, (ts_limit)k)) continue;
      const char* unit = k == TS_LIMIT_SPEED      ? units_speed[j->type == TS_JOINT_PRISMATIC]
                         : k == TS_LIMIT_ENVELOPE ? "of the envelope"
                                                  : ts_limit_unit((ts_limit)k, j->type);
      fputs("    <testcase classname=\"", f);
      ts_xml_text(f, m->name);
      fputc('.', f);
      ts_xml_text(f, j->name);
      fprintf(f, "\" name=\"%s\" time=\"0\"", ts_limit_name((ts_limit)k));
      if (isnan(c->limit[k])) {
        fputs("><skipped message=\"no limit set\"/></testcase>\n", f);
      } else if (!c->pass[k] && k == TS_LIMIT_GEAR_LIFE) {
        // the life must reach the required hours, with the margin: life >= required / (1 - m)
        char v[32], l[32];
        fprintf(f, "><failure message=\"%s %s %s h falls short of the required %s h / %.4g",
                j->name, ts_limit_name((ts_limit)k), ts_fmt_shortest(v, c->value[k]),
                ts_fmt_shortest(l, c->limit[k]), 1 - r->margin);
        fprintf(f, " (utilisation %.1f%%, margin %g)\"/></testcase>\n", 100 * c->util[k],
                r->margin);
      } else if (!c->pass[k] && k == TS_LIMIT_MOTOR_TEMPERATURE) {
        // the rise above ambient against the allowed rise
        char v[32], l[32];
        fprintf(f,
                "><failure message=\"%s %s %s C rises above ambient by more than %.4g%% of what "
                "the limit %s C allows",
                j->name, ts_limit_name((ts_limit)k), ts_fmt_shortest(v, c->value[k]),
                100 * (1 - r->margin), ts_fmt_shortest(l, c->limit[k]));
        fprintf(f, " (utilisation %.1f%%, margin %g)\"/></testcase>\n", 100 * c->util[k],
                r->margin);
      } else if (!c->pass[k]) {
        char v[32], l[32];
        fprintf(f, "><failure message=\"%s %s %s exceeds %.4g%% of the limit %s %s", j->name,
                ts_limit_name((ts_limit)k), ts_fmt_shortest(v, c->value[k]), 100 * (1 - r->margin),
                ts_fmt_shortest(l, c->limit[k]), unit);
        fprintf(f, " (utilisation %.1f%%, margin %g)\"/></testcase>\n", 100 * c->util[k],
                r->margin);
      } else {
        fputs("/>\n", f);
      }
    }
  }
  if (sp) {
    fputs("    <testcase classname=\"", f);
    ts_xml_text(f, m->name);
    fputs("\" name=\"stop_held\" time=\"0\"", f);
    if (sp->failed_sample != SIZE_MAX) {
      char t0[32], t1[32];
      fprintf(f, "><failure message=\"in the stop from t = %s s, ",
              ts_fmt_shortest(t0, sp->t[sp->failed_sample]));
      ts_xml_text(f, m->joints[sp->failed_joint].name);
      fprintf(f, " %s, %s s after the signal\"/></testcase>\n", ts_stop_end_text(sp->failed_end),
              ts_fmt_shortest(t1, sp->failed_time));
    } else {
      fputs("/>\n", f);
    }
    for (int i = 0; i < m->n; i++) {
      const ts_joint* j = &m->joints[i];
      double lim = ts_stop_gear_limit(j), v = sp->worst[i].flange.flange;
      fputs("    <testcase classname=\"", f);
      ts_xml_text(f, m->name);
      fputc('.', f);
      ts_xml_text(f, j->name);
      fputs("\" name=\"stop_momentary_peak\" time=\"0\"", f);
      if (isnan(lim)) {
        fputs("><skipped message=\"no gear momentary_peak\"/></testcase>\n", f);
      } else if (!ts_stop_gear_ok(j, v, r->margin)) {
        char a[32], b[32], c0[32];
        fprintf(f, "><failure message=\"");
        ts_xml_text(f, j->name);
        fprintf(f,
                " gear torque %s %s in the stop from t = %s s exceeds %.4g%% of its momentary peak "
                "%s %s"
                " (utilisation %.1f%%, margin %g)\"/></testcase>\n",
                ts_fmt_shortest(a, v), ts_joint_effort_unit(j->type),
                ts_fmt_shortest(c0, sp->t[sp->worst[i].flange_sample]), 100 * (1 - r->margin),
                ts_fmt_shortest(b, lim), ts_joint_effort_unit(j->type), 100 * v / lim, r->margin);
      } else {
        fputs("/>\n", f);
      }
    }
  }
  for (int i = 0; w && w->check && i < m->n; i++) {
    const ts_joint* j = &m->joints[i];
    const ts_worst_check* c = &w->check[i];
    for (int k = 0; k < TS_WORST_LIMIT_COUNT; k++) {
      fputs("    <testcase classname=\"", f);
      ts_xml_text(f, m->name);
      fputc('.', f);
      ts_xml_text(f, j->name);
      fprintf(f, "\" name=\"%s\" time=\"0\"", ts_worst_limit_name((ts_worst_limit)k));
      if (isnan(c->limit[k])) {
        fputs("><skipped message=\"no limit set\"/></testcase>\n", f);
      } else if (!c->pass[k]) {
        char v[32], l[32];
        fprintf(f,
                "><failure message=\"%s worst holding torque %s exceeds %.4g%% of the limit %s %s",
                j->name, ts_fmt_shortest(v, w->joint[i].value), 100 * (1 - r->margin),
                ts_fmt_shortest(l, c->limit[k]), ts_joint_effort_unit(j->type));
        fprintf(f, " (utilisation %.1f%%, margin %g)\"/></testcase>\n", 100 * c->util[k],
                r->margin);
      } else {
        fputs("/>\n", f);
      }
    }
  }
  fputs("  </testsuite>\n</testsuites>\n", f);
  return ferror(f) ? TS_ERR_IO : TS_OK;
}

//------------------------------------------------------------------------------------------------
// Baseline: an earlier check's JSON (JSON is YAML, so the YAML tree reads it)
//------------------------------------------------------------------------------------------------

#include <stdlib.h>

#include "yaml_doc.h"

static int read_baseline(ts_yld* L, const ts_yn* root, ts_baseline* b) {
  char kb[96];
  if (root->kind != TS_YN_MAP) {
    return ts_yd_fail(L, root, "a check JSON must be an object, got %s",
                      ts_yd_kind_name(kb, sizeof kb, root));
  }
  const ts_yn* joints = ts_yd_map_get(root, "joints");
  if (!joints || joints->kind != TS_YN_SEQ) {
    return ts_yd_fail(L, joints ? joints : root, "a check JSON needs a \"joints\" array");
  }
  b->n = joints->n;
  b->name = calloc((size_t)(b->n ? b->n : 1), sizeof *b->name);
  b->util = calloc((size_t)(b->n ? b->n : 1), sizeof *b->util);
  if (!b->name || !b->util) return ts_yd_nomem(L);
  for (int i = 0; i < b->n; i++) {
    const ts_yn* j = joints->kids[i];
    if (j->kind != TS_YN_MAP) return ts_yd_fail(L, j, "joints[%d] must be an object", i);
    const ts_yn* name = ts_yd_map_get(j, "name");
    const char* text = NULL;
    if (!name) return ts_yd_fail(L, j, "joints[%d] has no \"name\"", i);
    if (ts_yd_text(L, name, "name", &text)) return -1;
    snprintf(b->name[i], TS_NAME_MAX, "%s", text);
    for (int k = 0; k < i; k++) {
      if (strcmp(b->name[k], b->name[i]) == 0) {
        return ts_yd_fail(L, name, "joint '%s' appears twice", b->name[i]);
      }
    }
    const ts_yn* u = ts_yd_map_get(j, "utilization");
    for (int k = 0; k < TS_LIMIT_COUNT; k++) {
      b->util[i][k] = NAN;
      static const char* keys[TS_LIMIT_LUMPED] = {"peak", "continuous", "speed", "envelope"};
      const char* key = k < TS_LIMIT_LUMPED ? keys[k] : ts_limit_name((ts_limit)k);
      if (u && u->kind != TS_YN_MAP) {
        return ts_yd_fail(L, u, "joints[%d].utilization must be an object", i);
      }
      const ts_yn* v = u ? ts_yd_map_get(u, key) : NULL;
      if (v && !v->null && ts_yd_num(L, v, key, &b->util[i][k])) return -1;
    }
  }
  return 0;
}

static int walk_baseline(ts_yld* L, const ts_yn* root, void* ctx) {
  return read_baseline(L, root, ctx);
}

ts_status ts_baseline_load(ts_baseline** out, const char* path, char* err, size_t err_sz) {
  *out = NULL;
  char* text = NULL;
  size_t len = 0;
  const char* fname = NULL;
  ts_status st = ts_yd_read_file(path, "baseline", &text, &len, &fname, err, err_sz);
  if (st != TS_OK) return st;
  ts_baseline* b = calloc(1, sizeof *b);
  ts_yld L = {fname, "baseline", err, err_sz, TS_OK, NULL, 0, 0};
  if (!b) {
    free(text);
    ts_yd_nomem(&L);
    return L.st;
  }
  st = ts_yd_walk(&L, text, len, walk_baseline, b);
  free(L.warn);
  free(text);
  if (st != TS_OK) {
    ts_baseline_destroy(b);
    return st;
  }
  *out = b;
  return TS_OK;
}

void ts_baseline_destroy(ts_baseline* b) {
  if (!b) return;
  free(b->name);
  free(b->util);
  free(b);
}
