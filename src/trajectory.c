// torquesize: joint trajectories read from CSV, as a streaming reader and as a whole
// trajectory in memory.
//
// The reader keeps one buffer that is refilled with fread() in large blocks and grows only to
// the longest line; lines and fields are cut in place (the separators become NULs) and parsed
// without copying, so memory does not depend on the length of the file.
#include "torquesize/trajectory.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "text_util.h"

#if defined(__GNUC__)
#define TS_PRINTF(a, b) __attribute__((format(printf, a, b)))
#else
#define TS_PRINTF(a, b)
#endif

#define TS_COL_MAX (1 + 3 * TS_MAX_DOF + 6)  // t, q, qd, qdd of every joint, the wrench
#define TS_COLNAME_MAX (TS_NAME_MAX + 8)     // "qdd." + a joint name
#define TS_BUF_INIT ((size_t)1 << 18)        // first size of the line buffer (bytes)
#define TS_LINE_MAX ((size_t)1 << 26)        // longest line accepted (bytes)
#define TS_MSG_MAX 512                       // a stored error message

// what a column holds (COL_W: a component of the wrench at the tool, its index in joint[])
enum { COL_T, COL_Q, COL_QD, COL_QDD, COL_W };

// the wrench columns, in the order of ts_traj's wrench rows
static const char* const k_wrench_cols[6] = {"fx", "fy", "fz", "mx", "my", "mz"};

struct ts_traj_reader {
  FILE* f;                                // not owned
  char* fname;                            // name used in messages (owned)
  int ndof;                               // joints of the model
  int ncol;                               // columns of the header
  unsigned char kind[TS_COL_MAX];         // COL_T .. COL_QDD per column
  int joint[TS_COL_MAX];                  // joint index per column (-1 for t)
  char name[TS_COL_MAX][TS_COLNAME_MAX];  // column names, for messages
  unsigned char has_qd[TS_MAX_DOF];       // 1 when joint j has a velocity column
  unsigned char has_qdd[TS_MAX_DOF];      // 1 when joint j has an acceleration column
  int has_wrench;                         // 1 when the file has the six wrench columns
  // line buffer: unread bytes are buf[beg .. end); one byte is kept for a final NUL
  char* buf;
  size_t cap, beg, end;
  int eof;
  long line;             // physical line number of the line last taken (1-based)
  long nul_col;          // column of a NUL byte found in the line last taken
  size_t nsamples;       // samples read so far
  double last_t;         // time of the last sample
  long last_t_line;      // line of the last sample
  ts_status failed;      // sticky error status (TS_OK while healthy)
  char msg[TS_MSG_MAX];  // the message of that error
};

//------------------------------------------------------------------------------------------------
// Messages
//------------------------------------------------------------------------------------------------

// write "FILE:LINE[:COL]: error: MESSAGE" into err (err may be NULL); line or col <= 0 omits it
static void TS_PRINTF(6, 7) set_err(char* err, size_t err_sz, const char* fname, long line,
                                    long col, const char* fmt, ...) {
  if (!err || err_sz == 0) return;
  int n;
  if (line > 0 && col > 0)
    n = snprintf(err, err_sz, "%s:%ld:%ld: error: ", fname, line, col);
  else if (line > 0)
    n = snprintf(err, err_sz, "%s:%ld: error: ", fname, line);
  else
    n = snprintf(err, err_sz, "%s: error: ", fname);
  if (n < 0 || (size_t)n >= err_sz) return;
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(err + n, err_sz - (size_t)n, fmt, ap);
  va_end(ap);
}

// record an error in the reader (sticky) and copy it to the caller's err
static ts_status TS_PRINTF(5, 6)
    reader_fail(ts_traj_reader* r, ts_status st, char* err, size_t err_sz, const char* fmt, ...) {
  r->failed = st;
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(r->msg, sizeof r->msg, fmt, ap);
  va_end(ap);
  if (err && err_sz) snprintf(err, err_sz, "%s", r->msg);
  return st;
}

//------------------------------------------------------------------------------------------------
// Lines
//------------------------------------------------------------------------------------------------

// next physical line, NUL-terminated in place without its "\n" or "\r\n".
// returns 1 with a line, 0 at the end of the file, -1 on a read error, -2 for a line too long
static int next_line(ts_traj_reader* r, char** out, size_t* len) {
  for (;;) {
    char* s = r->buf + r->beg;
    size_t avail = r->end - r->beg;
    char* nl = avail ? memchr(s, '\n', avail) : NULL;
    if (nl || (r->eof && avail > 0)) {
      // a whole line, or the last line of a file that does not end with a newline
      size_t n = nl ? (size_t)(nl - s) : avail;
      s[n] = '\0';
      r->beg += nl ? n + 1 : n;
      if (n > 0 && s[n - 1] == '\r') s[--n] = '\0';
      r->line++;
      *out = s;
      *len = n;
      // a NUL byte would silently end the line early: refuse it
      char* nul = memchr(s, '\0', n);
      if (nul) {
        r->nul_col = (long)(nul - s) + 1;
        return -4;
      }
      return 1;
    }
    if (r->eof) return 0;

    // move the partial line to the front, grow the buffer when it is full, refill
    if (r->beg > 0) {
      memmove(r->buf, s, avail);
      r->beg = 0;
      r->end = avail;
    }
    if (r->end + 1 >= r->cap) {
      if (r->cap >= TS_LINE_MAX) return -2;
      char* nb = realloc(r->buf, 2 * r->cap);
      if (!nb) return -3;
      r->buf = nb;
      r->cap *= 2;
    }
    size_t got = fread(r->buf + r->end, 1, r->cap - 1 - r->end, r->f);
    r->end += got;
    if (got == 0) {
      if (ferror(r->f)) return -1;
      r->eof = 1;
    }
  }
}

static int is_blank(char c) { return c == ' ' || c == '\t'; }

// 1 when a line is blank or a comment ('#' as its first non-blank character)
static int skip_line(const char* s) {
  while (is_blank(*s) || *s == '\r') s++;
  return *s == '\0' || *s == '#';
}

// report a failure of next_line()
static ts_status line_fail(ts_traj_reader* r, int rc, char* err, size_t err_sz) {
  long at = r->line + 1;
  if (rc == -4)
    return reader_fail(r, TS_ERR_INPUT, err, err_sz, "%s:%ld:%ld: error: a NUL byte in the file",
                       r->fname, r->line, r->nul_col);
  if (rc == -1)
    return reader_fail(r, TS_ERR_IO, err, err_sz, "%s:%ld: error: read error: %s", r->fname, at,
                       strerror(errno));
  if (rc == -2)
    return reader_fail(r, TS_ERR_INPUT, err, err_sz, "%s:%ld: error: line longer than %zu bytes",
                       r->fname, at, (size_t)TS_LINE_MAX);
  return reader_fail(r, TS_ERR_NOMEM, err, err_sz, "%s:%ld: error: out of memory", r->fname, at);
}

//------------------------------------------------------------------------------------------------
// Numbers
//------------------------------------------------------------------------------------------------

// the shortest "%.*g" spelling of v that reads back as v (for messages)
static void fmt_shortest(char out[32], double v) {
  for (int p = 1; p <= 17; p++) {
    snprintf(out, 32, "%.*g", p, v);
    if (strtod(out, NULL) == v) return;
  }
}

//------------------------------------------------------------------------------------------------
// Header
//------------------------------------------------------------------------------------------------

// index of the joint called name (n bytes), or -1
static int joint_by_name(const ts_model* m, const char* name, size_t n) {
  if (n == 0 || n >= TS_NAME_MAX) return -1;
  for (int j = 0; j < m->n; j++)
    if (strncmp(m->joints[j].name, name, n) == 0 && m->joints[j].name[n] == '\0') return j;
  return -1;
}

// joint of an index form "<i>" (1-based, decimal, no sign or leading zero), or -1
static int joint_by_index(const ts_model* m, const char* s) {
  if (*s < '1' || *s > '9') return -1;
  long i = 0;
  for (; *s; s++) {
    if (*s < '0' || *s > '9') return -1;
    i = i * 10 + (*s - '0');
    if (i > m->n) return -1;
  }
  return (int)i - 1;
}

// what a column name means: COL_T, a joint's COL_Q / COL_QD / COL_QDD, or COL_W (with the
// component in *joint); -1 when unknown. precedence: "t", then q.NAME / qd.NAME / qdd.NAME, then
// a bare NAME, then q<i> / qd<i> / qdd<i>, then fx, fy, fz, mx, my, mz
static int match_column(const ts_model* m, const char* s, int* joint) {
  static const char* const prefix[3] = {"qdd", "qd", "q"};
  static const int kinds[3] = {COL_QDD, COL_QD, COL_Q};
  *joint = -1;
  if (strcmp(s, "t") == 0) return COL_T;
  for (int i = 0; i < 3; i++) {
    size_t n = strlen(prefix[i]);
    if (strncmp(s, prefix[i], n) == 0 && s[n] == '.') {
      *joint = joint_by_name(m, s + n + 1, strlen(s + n + 1));
      return *joint >= 0 ? kinds[i] : -1;
    }
  }
  *joint = joint_by_name(m, s, strlen(s));
  if (*joint >= 0) return COL_Q;
  for (int i = 0; i < 3; i++) {
    size_t n = strlen(prefix[i]);
    if (strncmp(s, prefix[i], n) == 0 && (*joint = joint_by_index(m, s + n)) >= 0) return kinds[i];
  }
  for (int c = 0; c < 6; c++) {
    if (strcmp(s, k_wrench_cols[c]) == 0) {
      *joint = c;
      return COL_W;
    }
  }
  *joint = -1;
  return -1;
}

static const char* kind_word(int kind) {
  switch (kind) {
    case COL_Q: return "position";
    case COL_QD: return "velocity";
    case COL_QDD: return "acceleration";
    case COL_W: return "wrench component";
    default: return "time";
  }
}

// parse the header line (NUL-terminated, at line r->line) into the column map
static ts_status parse_header(ts_traj_reader* r, const ts_model* m, char* line, char* err,
                              size_t err_sz) {
  // where each quantity was found (column index + 1; 0 = absent)
  int at_t = 0, at_w[6] = {0};
  int at[3][TS_MAX_DOF];
  memset(at, 0, sizeof at);

  char* p = line;
  for (int c = 0;; c++) {
    char* comma = strchr(p, ',');
    char* fend = comma ? comma : p + strlen(p);
    // trim blanks around the name
    char* s = p;
    while (s < fend && is_blank(*s)) s++;
    char* e = fend;
    while (e > s && is_blank(e[-1])) e--;
    *e = '\0';
    long col = (long)(s - line) + 1;

    if (s == e)
      return reader_fail(r, TS_ERR_INPUT, err, err_sz,
                         "%s:%ld:%ld: error: empty column name in the header (column %d)", r->fname,
                         r->line, col, c + 1);
    if (c >= TS_COL_MAX)
      return reader_fail(r, TS_ERR_INPUT, err, err_sz,
                         "%s:%ld:%ld: error: too many columns in the header (at most %d for "
                         "%d joints)",
                         r->fname, r->line, col, 1 + 3 * m->n + 6, m->n);

    int j;
    int kind = match_column(m, s, &j);
    if (kind < 0)
      return reader_fail(r, TS_ERR_INPUT, err, err_sz,
                         "%s:%ld:%ld: error: unknown column '%.*s' (expected t and, per joint, "
                         "q.NAME, NAME or qI; qd.NAME or qdI; qdd.NAME or qddI; optionally the "
                         "wrench at the tool fx, fy, fz, mx, my, mz)",
                         r->fname, r->line, col, TS_COLNAME_MAX, s);
    int* slot = kind == COL_T ? &at_t : kind == COL_W ? &at_w[j] : &at[kind - COL_Q][j];
    int of_joint = kind != COL_T && kind != COL_W;
    if (*slot)
      return reader_fail(r, TS_ERR_INPUT, err, err_sz,
                         "%s:%ld:%ld: error: duplicate column '%s': the %s%s%s%s is already "
                         "column %d ('%s')",
                         r->fname, r->line, col, s, kind_word(kind), of_joint ? " of joint '" : "",
                         of_joint ? m->joints[j].name : "", of_joint ? "'" : "", *slot,
                         r->name[*slot - 1]);
    *slot = c + 1;
    r->kind[c] = (unsigned char)kind;
    r->joint[c] = j;
    snprintf(r->name[c], TS_COLNAME_MAX, "%s", s);
    r->ncol = c + 1;
    if (!comma) break;
    p = comma + 1;
  }

  if (!at_t)
    return reader_fail(r, TS_ERR_INPUT, err, err_sz, "%s:%ld: error: missing column 't' (time)",
                       r->fname, r->line);
  for (int j = 0; j < m->n; j++) {
    if (!at[0][j])
      return reader_fail(r, TS_ERR_INPUT, err, err_sz,
                         "%s:%ld: error: missing column 'q.%s' (position of joint %d '%s'; also "
                         "accepted: '%s' or 'q%d')",
                         r->fname, r->line, m->joints[j].name, j + 1, m->joints[j].name,
                         m->joints[j].name, j + 1);
    r->has_qd[j] = at[1][j] != 0;
    r->has_qdd[j] = at[2][j] != 0;
  }
  // the wrench at the tool: all six columns or none
  int nw = 0;
  for (int c = 0; c < 6; c++) nw += at_w[c] != 0;
  for (int c = 0; nw > 0 && c < 6; c++) {
    if (!at_w[c])
      return reader_fail(r, TS_ERR_INPUT, err, err_sz,
                         "%s:%ld: error: missing column '%s': the wrench at the tool needs all six "
                         "columns fx, fy, fz, mx, my, mz (or none)",
                         r->fname, r->line, k_wrench_cols[c]);
  }
  r->has_wrench = nw == 6;
  return TS_OK;
}

//------------------------------------------------------------------------------------------------
// Streaming reader
//------------------------------------------------------------------------------------------------

ts_status ts_traj_reader_open(ts_traj_reader** out, FILE* f, const char* fname, const ts_model* m,
                              char* err, size_t err_sz) {
  if (!out) return TS_ERR_USAGE;
  *out = NULL;
  if (!fname) fname = "<input>";
  if (!f || !m || m->n < 1 || m->n > TS_MAX_DOF || !m->joints) {
    set_err(err, err_sz, fname, 0, 0, "invalid arguments to ts_traj_reader_open");
    return TS_ERR_USAGE;
  }
  ts_traj_reader* r = calloc(1, sizeof *r);
  size_t flen = strlen(fname);
  if (r) r->fname = malloc(flen + 1);
  if (r && r->fname) r->buf = malloc(TS_BUF_INIT);
  if (!r || !r->fname || !r->buf) {
    ts_traj_reader_close(r);
    set_err(err, err_sz, fname, 0, 0, "out of memory");
    return TS_ERR_NOMEM;
  }
  memcpy(r->fname, fname, flen + 1);
  r->f = f;
  r->ndof = m->n;
  r->cap = TS_BUF_INIT;

  // the header: the first line that is neither blank nor a comment
  char* line = NULL;
  size_t len = 0;
  for (;;) {
    int rc = next_line(r, &line, &len);
    if (rc < 0) {
      ts_status st = line_fail(r, rc, err, err_sz);
      ts_traj_reader_close(r);
      return st;
    }
    if (rc == 0) {
      set_err(err, err_sz, r->fname, r->line > 0 ? r->line : 1, 0,
              "%s: no header line (expected a line such as 't,q.%s,...')",
              r->line > 0 ? "only comments and blank lines" : "empty file", m->joints[0].name);
      ts_traj_reader_close(r);
      return TS_ERR_INPUT;
    }
    // a UTF-8 byte order mark at the start of the file is ignored
    if (r->line == 1 && len >= 3 && memcmp(line, "\xEF\xBB\xBF", 3) == 0) {
      line += 3;
      len -= 3;
    }
    if (!skip_line(line)) break;
  }
  // a waypoint spec (YAML) given where a trajectory belongs: say what to do with it
  if ((flen > 5 && strcmp(fname + flen - 5, ".yaml") == 0) ||
      (flen > 4 && strcmp(fname + flen - 4, ".yml") == 0) ||
      (len >= 7 && memcmp(line, "joints:", 7) == 0)) {
    set_err(err, err_sz, r->fname, r->line, 1,
            "this is a waypoint spec (YAML), not a trajectory CSV: write its trajectory first "
            "(torquesize traj %s --model MODEL -o CSV); optimize and sweep take a spec as it is",
            fname);
    ts_traj_reader_close(r);
    return TS_ERR_INPUT;
  }
  ts_status st = parse_header(r, m, line, err, err_sz);
  if (st != TS_OK) {
    ts_traj_reader_close(r);
    return st;
  }
  *out = r;
  return TS_OK;
}

int ts_traj_reader_complete(const ts_traj_reader* r) {
  if (!r) return 0;
  for (int j = 0; j < r->ndof; j++)
    if (!r->has_qd[j] || !r->has_qdd[j]) return 0;
  return 1;
}

// end of the field that starts at s: its comma or the end of the line
static char* field_end(char* s, char* lend) {
  char* c = memchr(s, ',', (size_t)(lend - s));
  return c ? c : lend;
}

// parse one data row (NUL-terminated, len bytes, at line r->line) into sample k of the
// caller's buffers
static ts_status parse_row(ts_traj_reader* r, char* line, size_t len, size_t k, double* t,
                           double* q, double* qd, double* qdd, double* wrench, char* err,
                           size_t err_sz) {
  char* p = line;
  char* lend = line + len;
  size_t base = k * (size_t)r->ndof;
  double tk = 0.0;
  long tcol = 1;
  for (int c = 0; c < r->ncol; c++) {
    // the number, with blanks around it, up to a comma or the end of the line
    char* s = p;
    while (is_blank(*s)) s++;
    long col = (long)(s - line) + 1;
    double v = 0.0;
    const char* e = ts_parse_double(s, lend, &v);
    if (!e) {
      // what the number reader does not take ("+inf", "+nan"), strtod() may: on the field
      // alone, NUL-terminated in place
      char* fend = field_end(s, lend);
      char save = *fend;
      *fend = '\0';
      char* se = NULL;
      v = strtod(s, &se);
      e = se;
      *fend = save;
    }
    char* x = s + (e - s);
    while (is_blank(*x)) x++;
    if (e == s || (*x != ',' && x != lend)) {
      char* fend = field_end(s, lend);
      while (fend > s && is_blank(fend[-1])) fend--;
      *fend = '\0';
      if (s == fend)
        return reader_fail(r, TS_ERR_INPUT, err, err_sz,
                           "%s:%ld:%ld: error: empty field in column '%s'", r->fname, r->line, col,
                           r->name[c]);
      return reader_fail(r, TS_ERR_INPUT, err, err_sz,
                         "%s:%ld:%ld: error: '%.40s' in column '%s' is not a number", r->fname,
                         r->line, col, s, r->name[c]);
    }
    if (!isfinite(v)) {
      *x = '\0';
      return reader_fail(r, TS_ERR_INPUT, err, err_sz,
                         "%s:%ld:%ld: error: '%.40s' in column '%s' is not a finite number",
                         r->fname, r->line, col, s, r->name[c]);
    }
    // the field count
    if (x == lend && c < r->ncol - 1)
      return reader_fail(r, TS_ERR_INPUT, err, err_sz,
                         "%s:%ld: error: too few fields: expected %d, found %d", r->fname, r->line,
                         r->ncol, c + 1);
    if (x != lend && c == r->ncol - 1) {
      int found = r->ncol;
      for (char* y = x; y; y = memchr(y + 1, ',', (size_t)(lend - y - 1))) found++;
      return reader_fail(r, TS_ERR_INPUT, err, err_sz,
                         "%s:%ld:%ld: error: too many fields: expected %d, found %d", r->fname,
                         r->line, (long)(x - line) + 2, r->ncol, found);
    }

    switch (r->kind[c]) {
      case COL_T:
        tk = v;
        tcol = col;
        break;
      case COL_Q: q[base + (size_t)r->joint[c]] = v; break;
      case COL_QD:
        if (qd) qd[base + (size_t)r->joint[c]] = v;
        break;
      case COL_QDD:
        if (qdd) qdd[base + (size_t)r->joint[c]] = v;
        break;
      default:
        if (wrench) wrench[6 * k + (size_t)r->joint[c]] = v;
        break;
    }
    p = x + 1;
  }

  // time strictly increasing across the whole file
  if (r->nsamples > 0 && !(tk > r->last_t)) {
    char now[32], before[32];
    fmt_shortest(now, tk);
    fmt_shortest(before, r->last_t);
    if (tk == r->last_t)
      return reader_fail(r, TS_ERR_INPUT, err, err_sz,
                         "%s:%ld:%ld: error: duplicate time %s (also at line %ld); time must be "
                         "strictly increasing",
                         r->fname, r->line, tcol, now, r->last_t_line);
    return reader_fail(r, TS_ERR_INPUT, err, err_sz,
                       "%s:%ld:%ld: error: time %s is before the previous sample's %s (line "
                       "%ld); time must be strictly increasing",
                       r->fname, r->line, tcol, now, before, r->last_t_line);
  }
  t[k] = tk;
  r->last_t = tk;
  r->last_t_line = r->line;
  return TS_OK;
}

int ts_traj_reader_has_wrench(const ts_traj_reader* r) { return r ? r->has_wrench : 0; }

ts_status ts_traj_reader_read(ts_traj_reader* r, size_t cap, size_t* got, double* t, double* q,
                              double* qd, double* qdd, char* err, size_t err_sz) {
  return ts_traj_reader_read_ext(r, cap, got, t, q, qd, qdd, NULL, err, err_sz);
}

ts_status ts_traj_reader_read_ext(ts_traj_reader* r, size_t cap, size_t* got, double* t, double* q,
                                  double* qd, double* qdd, double* wrench, char* err,
                                  size_t err_sz) {
  if (got) *got = 0;
  if (!r || !got || !t || !q || cap == 0) {
    if (r) set_err(err, err_sz, r->fname, 0, 0, "invalid arguments to ts_traj_reader_read");
    return TS_ERR_USAGE;
  }
  if (r->failed != TS_OK) {
    if (err && err_sz) snprintf(err, err_sz, "%s", r->msg);
    return r->failed;
  }

  size_t k = 0;
  while (k < cap) {
    char* line = NULL;
    size_t len = 0;
    int rc = next_line(r, &line, &len);
    if (rc < 0) return line_fail(r, rc, err, err_sz);
    if (rc == 0) {
      // the end: a trajectory needs two samples (a duration and a derivative)
      if (r->nsamples < 2)
        return reader_fail(r, TS_ERR_INPUT, err, err_sz,
                           "%s:%ld: error: the trajectory has %zu sample%s; at least 2 are "
                           "needed",
                           r->fname, r->line > 0 ? r->line : 1, r->nsamples,
                           r->nsamples == 1 ? "" : "s");
      break;
    }
    if (skip_line(line)) continue;
    ts_status st = parse_row(r, line, len, k, t, q, qd, qdd, wrench, err, err_sz);
    if (st != TS_OK) return st;
    k++;
    r->nsamples++;
  }
  *got = k;
  return TS_OK;
}

void ts_traj_reader_close(ts_traj_reader* r) {
  if (!r) return;
  free(r->buf);
  free(r->fname);
  free(r);
}

//------------------------------------------------------------------------------------------------
// Whole trajectory
//------------------------------------------------------------------------------------------------

ts_traj* ts_traj_create(int ndof, size_t ns) {
  if (ndof < 1 || (ns > 0 && (size_t)ndof > SIZE_MAX / sizeof(double) / ns)) return NULL;
  ts_traj* tr = calloc(1, sizeof *tr);
  if (!tr) return NULL;
  size_t n1 = ns > 0 ? ns : 1;
  size_t nq = n1 * (size_t)ndof;
  tr->ndof = ndof;
  tr->ns = ns;
  tr->t = calloc(n1, sizeof(double));
  tr->q = calloc(nq, sizeof(double));
  tr->qd = calloc(nq, sizeof(double));
  tr->qdd = calloc(nq, sizeof(double));
  if (!tr->t || !tr->q || !tr->qd || !tr->qdd) {
    ts_traj_destroy(tr);
    return NULL;
  }
  return tr;
}

void ts_traj_destroy(ts_traj* tr) {
  if (!tr) return;
  free(tr->t);
  free(tr->q);
  free(tr->qd);
  free(tr->qdd);
  free(tr->wrench);
  free(tr);
}

ts_status ts_traj_alloc_wrench(ts_traj* tr) {
  if (!tr) return TS_ERR_USAGE;
  if (tr->wrench) return TS_OK;
  tr->wrench = calloc((tr->ns > 0 ? tr->ns : 1) * 6, sizeof(double));
  return tr->wrench ? TS_OK : TS_ERR_NOMEM;
}

// resize the arrays of tr to hold cap samples (contents kept); 0 on failure
static int traj_reserve(ts_traj* tr, size_t cap) {
  size_t nd = (size_t)tr->ndof;
  if (cap > SIZE_MAX / sizeof(double) / nd) return 0;
  double* p;
  if (!(p = realloc(tr->t, cap * sizeof(double)))) return 0;
  tr->t = p;
  if (!(p = realloc(tr->q, cap * nd * sizeof(double)))) return 0;
  tr->q = p;
  if (!(p = realloc(tr->qd, cap * nd * sizeof(double)))) return 0;
  tr->qd = p;
  if (!(p = realloc(tr->qdd, cap * nd * sizeof(double)))) return 0;
  tr->qdd = p;
  if (tr->wrench) {
    if (cap > SIZE_MAX / sizeof(double) / 6 || !(p = realloc(tr->wrench, cap * 6 * sizeof(double))))
      return 0;
    tr->wrench = p;
  }
  return 1;
}

ts_status ts_traj_reader_load(ts_traj_reader* r, ts_traj** out, char* err, size_t err_sz) {
  if (!out) return TS_ERR_USAGE;
  *out = NULL;
  if (!r) return TS_ERR_USAGE;
  if (r->failed != TS_OK) {
    if (err && err_sz) snprintf(err, err_sz, "%s", r->msg);
    return r->failed;
  }

  // read every remaining sample, doubling the arrays as they fill
  ts_status st = TS_OK;
  double* work = NULL;
  size_t nd = (size_t)r->ndof;
  size_t cap = 1024;
  ts_traj* tr = ts_traj_create(r->ndof, 0);
  if (tr && r->has_wrench && ts_traj_alloc_wrench(tr) != TS_OK) goto nomem;
  if (!tr || !traj_reserve(tr, cap)) goto nomem;
  for (;;) {
    if (tr->ns == cap) {
      if (cap > SIZE_MAX / 2 || !traj_reserve(tr, 2 * cap)) goto nomem;
      cap *= 2;
    }
    size_t got = 0;
    size_t k = tr->ns;
    st = ts_traj_reader_read_ext(r, cap - k, &got, tr->t + k, tr->q + k * nd, tr->qd + k * nd,
                                 tr->qdd + k * nd, tr->wrench ? tr->wrench + 6 * k : NULL, err,
                                 err_sz);
    if (st != TS_OK) goto fail;
    if (got == 0) break;
    tr->ns += got;
  }
  // samples taken by earlier ts_traj_reader_read() calls are not here: check the count again
  if (tr->ns < 2) {
    st = reader_fail(r, TS_ERR_INPUT, err, err_sz,
                     "%s:%ld: error: the trajectory has %zu sample%s; at least 2 are needed",
                     r->fname, r->line > 0 ? r->line : 1, tr->ns, tr->ns == 1 ? "" : "s");
    goto fail;
  }
  traj_reserve(tr, tr->ns);  // give back the slack; the old arrays stay valid if this fails

  // derive the velocities and accelerations the file lacks from the positions
  if (!ts_traj_reader_complete(r)) {
    work = malloc(4 * tr->ns * sizeof(double));
    if (!work) goto nomem;
    for (int j = 0; j < r->ndof; j++) {
      double* yd = r->has_qd[j] ? NULL : tr->qd + j;
      double* ydd = r->has_qdd[j] ? NULL : tr->qdd + j;
      if (yd || ydd) ts_spline_derivs(yd, ydd, tr->t, tr->q + j, tr->ns, nd, work);
    }
    free(work);
    // positions near the largest double, or time steps far apart, overflow the derivatives:
    // refuse them rather than hand on nan or inf
    for (size_t k = 0; k < tr->ns; k++) {
      for (int j = 0; j < r->ndof; j++) {
        if (isfinite(tr->qd[k * nd + j]) && isfinite(tr->qdd[k * nd + j])) continue;
        const char* col = "";
        for (int c = 0; c < r->ncol; c++) {
          if (r->kind[c] == COL_Q && r->joint[c] == j) col = r->name[c];
        }
        st = reader_fail(r, TS_ERR_INPUT, err, err_sz,
                         "%s: error: sample %zu (t = %g s): the velocity or acceleration derived "
                         "from column '%s' is not a finite number (positions or time steps out "
                         "of range)",
                         r->fname, k + 1, tr->t[k], col);
        goto fail;
      }
    }
  }
  *out = tr;
  return TS_OK;

nomem:
  st = reader_fail(r, TS_ERR_NOMEM, err, err_sz, "%s:%ld: error: out of memory", r->fname,
                   r->line > 0 ? r->line : 1);
fail:
  ts_traj_destroy(tr);
  return st;
}

ts_status ts_traj_load(ts_traj** out, const char* path, const ts_model* m, char* err,
                       size_t err_sz) {
  if (!out) return TS_ERR_USAGE;
  *out = NULL;
  if (!path || !m) {
    set_err(err, err_sz, path ? path : "<null>", 0, 0, "invalid arguments to ts_traj_load");
    return TS_ERR_USAGE;
  }
  int use_stdin = strcmp(path, "-") == 0;
  const char* fname = use_stdin ? "<stdin>" : path;
  FILE* f = use_stdin ? stdin : fopen(path, "rb");
  if (!f) {
    set_err(err, err_sz, fname, 0, 0, "cannot open: %s", strerror(errno));
    return TS_ERR_IO;
  }
  ts_traj_reader* r = NULL;
  ts_status st = ts_traj_reader_open(&r, f, fname, m, err, err_sz);
  if (st == TS_OK) st = ts_traj_reader_load(r, out, err, err_sz);
  ts_traj_reader_close(r);
  if (!use_stdin) fclose(f);
  return st;
}

void ts_traj_scale_speed(ts_traj* tr, double S) {
  if (!tr || !(S > 0.0) || !isfinite(S)) return;
  size_t nq = tr->ns * (size_t)tr->ndof;
  double S2 = S * S;
  for (size_t k = 0; k < tr->ns; k++) tr->t[k] /= S;
  for (size_t i = 0; i < nq; i++) {
    tr->qd[i] *= S;
    tr->qdd[i] *= S2;
  }
}

void ts_traj_copy_scaled(ts_traj* dst, const ts_traj* src, double S) {
  size_t nv = src->ns * (size_t)src->ndof * sizeof(double);
  memcpy(dst->t, src->t, src->ns * sizeof(double));
  memcpy(dst->q, src->q, nv);
  memcpy(dst->qd, src->qd, nv);
  memcpy(dst->qdd, src->qdd, nv);
  if (dst->wrench && src->wrench) memcpy(dst->wrench, src->wrench, src->ns * 6 * sizeof(double));
  ts_traj_scale_speed(dst, S);
}

// the rest thresholds of a trajectory: TS_REST_TOL times its largest |qd| and |qdd|
static void rest_tol(const ts_traj* tr, double* tv, double* ta) {
  size_t nq = tr->ns * (size_t)tr->ndof;
  double v = 0, a = 0;
  for (size_t i = 0; i < nq; i++) {
    v = fmax(v, fabs(tr->qd[i]));
    a = fmax(a, fabs(tr->qdd[i]));
  }
  *tv = TS_REST_TOL * v, *ta = TS_REST_TOL * a;
}

// is sample k at rest: every joint within the thresholds
static int at_rest(const ts_traj* tr, size_t k, double tv, double ta) {
  const double *qd = tr->qd + k * (size_t)tr->ndof, *qdd = tr->qdd + k * (size_t)tr->ndof;
  for (int j = 0; j < tr->ndof; j++) {
    if (!(fabs(qd[j]) <= tv) || !(fabs(qdd[j]) <= ta)) return 0;
  }
  return 1;
}

double ts_traj_dwell_time(const ts_traj* tr) {
  if (!tr || tr->ns < 2) return 0;
  double tv, ta, dwell = 0;
  rest_tol(tr, &tv, &ta);
  int prev = at_rest(tr, 0, tv, ta);
  for (size_t k = 1; k < tr->ns; k++) {
    int cur = at_rest(tr, k, tv, ta);
    if (prev && cur) dwell += tr->t[k] - tr->t[k - 1];
    prev = cur;
  }
  return dwell;
}

void ts_traj_copy_keep_dwells(ts_traj* dst, const ts_traj* src, double S) {
  ts_traj_copy_scaled(dst, src, S);
  if (src->ns < 2 || !(S > 0.0) || !isfinite(S)) return;
  double tv, ta;
  rest_tol(src, &tv, &ta);
  // times run by stretches from an anchor a: t'[k] = t'[a] + (t[k] - t[a]) in a dwell,
  // t'[a] + (t[k] - t[a]) / S while moving, so no rounding accumulates within a stretch
  size_t a = 0;
  int prev = at_rest(src, 0, tv, ta), dwelling = -1;
  for (size_t k = 1; k < src->ns; k++) {
    int cur = at_rest(src, k, tv, ta), dwell = prev && cur;
    if (dwell != dwelling) a = k - 1, dwelling = dwell;
    double dt = src->t[k] - src->t[a];
    dst->t[k] = dst->t[a] + (dwell ? dt : dt / S);
    prev = cur;
  }
}
