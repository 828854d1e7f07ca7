// torquesize CLI: argument helpers, atomic output files, messages.
#define _XOPEN_SOURCE 700
#include "cli_util.h"

#include <errno.h>
#include <time.h>
#include <math.h>
#include <signal.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

int ts_cli_exit_code(ts_status s) {
  switch (s) {
    case TS_OK: return TS_EXIT_OK;
    case TS_ERR_INPUT:
    case TS_ERR_USAGE:
    case TS_ERR_IO: return TS_EXIT_INPUT;
    default: return TS_EXIT_INTERNAL;
  }
}

void ts_cli_error(const char* fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  fputs("torquesize: error: ", stderr);
  vfprintf(stderr, fmt, ap);
  fputc('\n', stderr);
  va_end(ap);
}

static void track_tmp(char* tmp);
static void untrack_tmp(const char* tmp);

static char* str_dup(const char* s) {
  size_t n = strlen(s) + 1;
  char* d = malloc(n);
  if (d) memcpy(d, s, n);
  return d;
}

int ts_out_open(ts_out* o, const char* path) {
  memset(o, 0, sizeof *o);
  if (strcmp(path, "-") == 0) {
    o->f = stdout;
    return 0;
  }
  // write through a symbolic link to its target; a device or pipe (/dev/null, a FIFO) cannot
  // be replaced by rename, so it is written directly
  struct stat sb;
  char* target = NULL;
  int exists = stat(path, &sb) == 0;
  if (exists && S_ISDIR(sb.st_mode)) {
    fprintf(stderr, "%s: error: cannot write output file: it is a directory\n", path);
    return -1;
  }
  if (exists && !S_ISREG(sb.st_mode)) {
    o->f = fopen(path, "w");
    if (!o->f) {
      fprintf(stderr, "%s: error: cannot write output file: %s\n", path, strerror(errno));
      return -1;
    }
    o->path = str_dup(path);
    return o->path ? 0 : (ts_out_abort(o), ts_cli_error("out of memory"), -1);
  }
  target = exists ? realpath(path, NULL) : str_dup(path);
  o->path = target;
  // the temporary file sits in the target's folder (rename does not cross file systems) under
  // a short name, so that any target name that fits also leaves room for it
  size_t n = target ? strlen(target) + 16 : 0;
  o->tmp = target ? malloc(n) : NULL;
  o->buf = malloc(TS_OUT_BUF);
  if (!o->path || !o->tmp || !o->buf) {
    ts_cli_error("out of memory");
    ts_out_abort(o);
    return -1;
  }
  const char* slash = strrchr(target, '/');
  int dir_len = slash ? (int)(slash - target) + 1 : 0;
  snprintf(o->tmp, n, "%.*s.tsXXXXXX", dir_len, target);
  int fd = mkstemp(o->tmp);
  if (fd < 0) {
    fprintf(stderr, "%s: error: cannot create output file: %s\n", path, strerror(errno));
    free(o->tmp);
    o->tmp = NULL;
    ts_out_abort(o);
    return -1;
  }
  // the permissions a new file would get (or the replaced file's), not mkstemp's 0600
  mode_t mode;
  if (exists) {
    mode = sb.st_mode & 07777;
  } else {
    mode_t mask = umask(0);
    umask(mask);
    mode = 0666 & ~mask;
  }
  if (fchmod(fd, mode) != 0 || !(o->f = fdopen(fd, "w"))) {
    fprintf(stderr, "%s: error: cannot create output file: %s\n", path, strerror(errno));
    close(fd);
    ts_out_abort(o);
    return -1;
  }
  setvbuf(o->f, o->buf, _IOFBF, TS_OUT_BUF);
  track_tmp(o->tmp);
  return 0;
}

// Temporary files being written, removed by the signal handler when an interrupt (Ctrl-C) or a
// termination ends the run. The one piece of mutable global state in torquesize, because a
// signal handler has no other way to reach them.
#define TS_TMP_MAX 8
static char* volatile g_tmp[TS_TMP_MAX];

static void track_tmp(char* tmp) {
  for (int i = 0; i < TS_TMP_MAX; i++) {
    if (!g_tmp[i]) {
      g_tmp[i] = tmp;
      return;
    }
  }
}

static void untrack_tmp(const char* tmp) {
  for (int i = 0; i < TS_TMP_MAX; i++) {
    if (g_tmp[i] == tmp) g_tmp[i] = NULL;
  }
}

static void on_signal(int sig) {
  for (int i = 0; i < TS_TMP_MAX; i++) {
    if (g_tmp[i]) unlink(g_tmp[i]);
  }
  signal(sig, SIG_DFL);
  raise(sig);
}

void ts_cli_install_signal_cleanup(void) {
  struct sigaction sa;
  memset(&sa, 0, sizeof sa);
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  int sigs[] = {SIGINT, SIGTERM, SIGHUP, SIGPIPE};
  for (size_t i = 0; i < sizeof sigs / sizeof sigs[0]; i++) sigaction(sigs[i], &sa, NULL);
}

int ts_out_commit(ts_out* o) {
  int err = 0;  // the first failure's errno (a full disk shows up at the flush or the close)
  if (fflush(o->f) != 0 || ferror(o->f)) err = errno ? errno : EIO;
  if (o->path) {
    if (fclose(o->f) != 0 && !err) err = errno ? errno : EIO;
    o->f = NULL;
    if (!err && o->tmp && rename(o->tmp, o->path) != 0) err = errno;
    if (!err && o->tmp) {
      untrack_tmp(o->tmp);
      free(o->tmp);
      o->tmp = NULL;  // renamed: nothing to remove
    }
  }
  if (err) {
    fprintf(stderr, "%s: error: cannot write the output: %s (nothing was written)\n",
            o->path ? o->path : "<stdout>", strerror(err));
    ts_out_abort(o);
    return -1;
  }
  ts_out_abort(o);  // frees the names; nothing is left to remove
  return 0;
}

int ts_out_fail(ts_out* o) {
  int e = o->f && ferror(o->f) ? (errno ? errno : EIO) : 0;
  const char* name = o->path ? o->path : "<stdout>";
  if (e) {
    fprintf(stderr, "%s: error: cannot write the output: %s (nothing was written)\n", name,
            strerror(e));
  } else {
    fprintf(stderr, "%s: error: cannot write the output: a value cannot be written\n", name);
  }
  ts_out_abort(o);
  return e ? TS_EXIT_INPUT : TS_EXIT_INTERNAL;
}

void ts_out_abort(ts_out* o) {
  if (o->f && o->path) fclose(o->f);
  if (o->tmp) {
    unlink(o->tmp);  // first: a signal in between still finds it tracked and removes it
    untrack_tmp(o->tmp);
  }
  free(o->tmp);
  free(o->path);
  free(o->buf);
  memset(o, 0, sizeof *o);
}

double ts_cli_now(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

int ts_cli_cmp_double(const void* a, const void* b) {
  double x = *(const double*)a, y = *(const double*)b;
  return (x > y) - (x < y);
}

int ts_parse_positive(const char* s, double* out) {
  // decimal only, as in the files: [digits][.digits][e[+-]digits]
  for (const char* c = s; *c; c++) {
    if (!strchr("0123456789.eE+-", *c)) return -1;
  }
  char* end;
  errno = 0;
  double v = strtod(s, &end);
  if (end == s || *end != 0 || errno || !isfinite(v) || !(v > 0)) return -1;
  *out = v;
  return 0;
}

int ts_cli_parse_count(const char* s, unsigned long long lo, unsigned long long hi,
                       unsigned long long* out) {
  if (!s || !*s || *s == '-' || *s == '+' || *s == ' ') return -1;
  char* e;
  errno = 0;
  unsigned long long v = strtoull(s, &e, 10);
  if (e == s || errno == ERANGE || v < lo || v > hi) return -1;
  *out = v;
  return (*e == 0) ? 0 : -1;
}

int ts_cli_parse_shard(const char* s, size_t* k, size_t* n) {
  const char* slash = strchr(s, '/');
  char k_s[32];
  unsigned long long kv = 0, nv = 0;
  size_t kl = slash ? (size_t)(slash - s) : 0;
  if (!slash || kl == 0 || kl >= sizeof k_s) return -1;
  memcpy(k_s, s, kl);
  k_s[kl] = 0;
  if (ts_cli_parse_count(k_s, 0, SIZE_MAX, &kv) != 0 ||
      ts_cli_parse_count(slash + 1, 1, SIZE_MAX, &nv) != 0) {
    return -1;
  }
  *k = (size_t)kv;
  *n = (size_t)nv;
  return kv < nv ? 0 : -2;
}

int ts_cli_take_repeated(int argc, char** argv, const char* opt, const char* form,
                         const char* usage, const char*** vals, int* nvals, char*** rest,
                         int* nrest) {
  const char** v = calloc((size_t)argc + 1, sizeof *v);
  char** r = calloc((size_t)argc + 1, sizeof *r);
  if (!v || !r) {
    free(v), free(r);
    ts_cli_error("out of memory");
    return TS_EXIT_INTERNAL;
  }
  int nv = 0, nr = 0;
  for (int i = 0; i < argc; i++) {
    if (i > 0 && strcmp(argv[i], opt) == 0) {
      if (i + 1 >= argc || !argv[i + 1][0]) {
        ts_cli_error("%s needs a value %s\n%s", opt, form, ts_cli_help_hint(usage));
        free(v), free(r);
        return TS_EXIT_INPUT;
      }
      v[nv++] = argv[++i];
    } else {
      r[nr++] = argv[i];
    }
  }
  *vals = v, *nvals = nv, *rest = r, *nrest = nr;
  return TS_EXIT_OK;
}

int ts_cli_name_width(const ts_model* m) {
  size_t w = 12;
  for (int i = 0; i < m->n; i++) {
    size_t k = strlen(m->joints[i].name);
    if (k > w) w = k;
  }
  return (int)w;
}

ts_cli_common ts_cli_common_defaults(void) {
  ts_cli_common c = {1.0, TS_METHOD_LE, NAN, TS_SELECT_MASS, {NULL, TS_EFFORT_NONE, NULL}};
  return c;
}

int ts_cli_common_option(int argc, char** argv, int* i, const char* allowed, ts_cli_common* c) {
  static const struct {
    char letter;
    const char* name;
  } opts[] = {{'s', "--speed"}, {'m', "--method"},    {'g', "--margin"},   {'b', "--by"},
              {'t', "--tip"},   {'e', "--effort-as"}, {'a', "--actuators"}};
  const char* a = argv[*i];
  int which = -1;
  for (int k = 0; k < (int)(sizeof opts / sizeof opts[0]); k++) {
    if (strchr(allowed, opts[k].letter) && strcmp(a, opts[k].name) == 0) which = k;
  }
  if (which < 0) return 0;
  if (*i + 1 >= argc || !argv[*i + 1][0]) {
    ts_cli_error("%s needs a value", a);
    return -1;
  }
  const char* v = argv[++*i];
  char* end;
  switch (opts[which].letter) {
    case 's':
      if (ts_parse_positive(v, &c->speed) != 0) {
        ts_cli_error("--speed must be a positive number, not '%s'", v);
        return -1;
      }
      break;
    case 'm':
      c->method = ts_method_parse(v);
      if (c->method == TS_METHOD_COUNT) {
        ts_cli_error("--method must be le or rne, not '%s'", v);
        return -1;
      }
      break;
    case 'g':
      c->margin = strtod(v, &end);
      if (*end || !(c->margin >= 0 && c->margin < 1)) {
        ts_cli_error("--margin must be a number in [0, 1), not '%s'", v);
        return -1;
      }
      break;
    case 't':
      if (c->load.tip) {
        ts_cli_error("--tip is given twice");
        return -1;
      }
      c->load.tip = v;
      break;
    case 'e':
      if (c->load.effort_as != TS_EFFORT_NONE) {
        ts_cli_error("--effort-as is given twice");
        return -1;
      }
      if (strcmp(v, "peak") == 0) {
        c->load.effort_as = TS_EFFORT_PEAK;
      } else if (strcmp(v, "continuous") == 0) {
        c->load.effort_as = TS_EFFORT_CONTINUOUS;
      } else {
        ts_cli_error("--effort-as must be peak or continuous, not '%s'", v);
        return -1;
      }
      break;
    case 'a':
      if (c->load.actuators) {
        ts_cli_error("--actuators is given twice (put every joint in one overlay)");
        return -1;
      }
      c->load.actuators = v;
      break;
    default:
      if (strcmp(v, "mass") != 0 && strcmp(v, "price") != 0 && strcmp(v, "inertia_ratio") != 0) {
        ts_cli_error("--by must be mass, price or inertia_ratio, not '%s'", v);
        return -1;
      }
      c->by = v[0] == 'm' ? TS_SELECT_MASS : v[0] == 'p' ? TS_SELECT_PRICE : TS_SELECT_INERTIA;
  }
  return 1;
}

int ts_cli_parse(int argc, char** argv, const ts_cli_spec* spec, ts_cli_common* c, int* exit_code) {
  int npos = 0;
  *exit_code = TS_EXIT_INPUT;
  for (int i = 1; i < argc; i++) {
    const char* a = argv[i];
    if (strcmp(a, "-h") == 0 || strcmp(a, "--help") == 0) {
      fputs(spec->usage, stdout);
      *exit_code = TS_EXIT_OK;
      return 1;
    }
    int common = c ? ts_cli_common_option(argc, argv, &i, spec->common, c) : 0;
    if (common < 0) return 1;
    if (common) continue;
    int taken = 0;
    for (const ts_cli_valued* v = spec->valued; v && v->name && !taken; v++) {
      if (strcmp(a, v->name) != 0) continue;
      if (i + 1 >= argc || !argv[i + 1][0]) {
        ts_cli_error("%s needs a value\n%s", a, ts_cli_help_hint(spec->usage));
        return 1;
      }
      *v->value = argv[++i];
      taken = 1;
    }
    for (const ts_cli_flag* f = spec->flags; f && f->name && !taken; f++) {
      if (strcmp(a, f->name) == 0) *f->set = 1, taken = 1;
    }
    if (taken) continue;
    if (a[0] == '-' && a[1] != 0) {
      ts_cli_error("unknown option '%s'\n%s", a, ts_cli_help_hint(spec->usage));
      return 1;
    }
    if (npos == spec->n_positional) {
      ts_cli_error("unexpected argument '%s'\n%s", a, ts_cli_help_hint(spec->usage));
      return 1;
    }
    spec->positional[npos++] = a;
  }
  if (npos < spec->n_positional) {
    ts_cli_error("%s\n%s", spec->what, ts_cli_help_hint(spec->usage));
    return 1;
  }
  if (c && c->load.actuators && strcmp(c->load.actuators, "-") == 0) {
    for (int k = 0; k < npos; k++) {
      if (strcmp(spec->positional[k], "-") == 0) {
        ts_cli_error(
            "standard input can be read only once: give --actuators or the other '-' a file");
        return 1;
      }
    }
  }
  return 0;
}

double ts_cli_margin(const ts_cli_common* c, const ts_budget* budget) {
  if (!isnan(c->margin)) return c->margin;
  return budget && !isnan(budget->margin) ? budget->margin : 0.0;
}

int ts_cli_check_priced(const ts_catalog* cat, ts_select_by by) {
  if (by != TS_SELECT_PRICE) return 0;
  for (int k = 0; k < cat->n; k++) {
    if (isfinite(cat->entries[k].price)) return 0;
  }
  fprintf(stderr, "%s: error: --by price, but no entry has a price\n", cat->path);
  return -1;
}

double ts_cli_round_down(double x, int digits) {
  if (!(x > 0) || !isfinite(x)) return x;
  double p = pow(10.0, floor(log10(x)) - (digits - 1));
  double r = floor(x / p) * p;
  // the printed digits of r (%.Ng) must not exceed x: step down one unit where rounding would
  char buf[64];
  snprintf(buf, sizeof buf, "%.*g", digits, r);
  if (strtod(buf, NULL) > x) r -= p;
  return r;
}

const char* ts_cli_help_hint(const char* usage) {
  static char hint[96];
  const char* at = usage ? strstr(usage, "torquesize ") : NULL;
  size_t n = 0;
  if (at) {
    at += strlen("torquesize ");
    while (at[n] && at[n] != ' ' && at[n] != '\n' && n < 32) n++;
  }
  if (n > 0) {
    snprintf(hint, sizeof hint, "see 'torquesize %.*s --help'", (int)n, at);
  } else {
    snprintf(hint, sizeof hint, "see 'torquesize --help'");
  }
  return hint;
}
