// torquesize CLI: one loop that evaluates a trajectory for every command.
#define _POSIX_C_SOURCE 200809L  // pthreads
#include "cli_run.h"

#include <errno.h>
#include <pthread.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "cli_util.h"

#define CHUNK 1024
#define NSLOT \
  8  // chunks parsed ahead: the three threads of `torque` share two cores, and a
     // deeper queue keeps each busy while another is descheduled

int ts_cli_reader_abandoned = 0;

static int finite_all(const double* v, size_t k) {
  for (size_t i = 0; i < k; i++) {
    if (!isfinite(v[i])) return 0;
  }
  return 1;
}

static void scale(size_t ns, int n, double S, double* t, double* qd, double* qdd) {
  if (S == 1.0) return;
  for (size_t k = 0; k < ns; k++) t[k] /= S;
  for (size_t i = 0; i < ns * (size_t)n; i++) qd[i] *= S, qdd[i] *= S * S;
}

typedef struct run_state {
  const ts_cli_run* r;
  const char* tname;
  ts_dyn_ws* w;
  double* tau;
  double* terms;
  size_t done;    // samples handed on so far
  double last_t;  // time of the last sample handed on
} run_state;

// samples [0, ns) of a chunk: dynamics (CHUNK samples at a time, batched), the finiteness
// check, the callback; exit code
static int eval_chunk(run_state* S, size_t ns, const double* t, const double* q, const double* qd,
                      const double* qdd, const double* wrench) {
  const ts_cli_run* r = S->r;
  size_t n = (size_t)r->m->n, tn = TS_TERM_COUNT * n;
  for (size_t k0 = 0; k0 < ns; k0 += CHUNK) {
    size_t nk = ns - k0 < CHUNK ? ns - k0 : CHUNK;
    const double *q0 = q + k0 * n, *qd0 = qd + k0 * n, *qdd0 = qdd + k0 * n;
    double* terms = r->terms ? S->terms : NULL;
    ts_dyn_inverse_batch_ext(r->m, S->w, r->method, nk, S->tau, terms, q0, qd0, qdd0,
                             wrench ? wrench + k0 * 6 : NULL);
    for (size_t k = 0; k < nk; k++) {
      const double *qk = q0 + k * n, *qdk = qd0 + k * n, *qddk = qdd0 + k * n;
      const double *tau = S->tau + k * n, *tk = terms ? terms + k * tn : NULL;
      if (!isfinite(t[k0 + k]) || !finite_all(qdk, n) || !finite_all(qddk, n) ||
          (tk && !finite_all(tk, tn)) || !finite_all(tau, n)) {
        fprintf(stderr,
                "%s: error: sample %zu (t = %g s): the torque is not a finite number; a value of "
                "the model or trajectory, or --speed, is out of range\n",
                S->tname, S->done + 1, t[k0 + k]);
        return TS_EXIT_INPUT;
      }
      // the file's times increase strictly (the reader checks); divided by --speed, times a few
      // ulp apart (or denormal) can become equal
      if (S->done > 0 && !(t[k0 + k] > S->last_t)) {
        fprintf(stderr,
                "%s: error: sample %zu (t = %g s): at --speed %g the times are no longer "
                "increasing\n",
                S->tname, S->done + 1, t[k0 + k], r->speed);
        return TS_EXIT_INPUT;
      }
      const double* wk = wrench ? wrench + (k0 + k) * 6 : NULL;
      int rc = r->on_sample_wrench
                   ? r->on_sample_wrench(r->ctx, S->done, t[k0 + k], qk, qdk, qddk, tau, tk, wk)
                   : r->on_sample(r->ctx, S->done, t[k0 + k], qk, qdk, qddk, tau, tk);
      if (rc) return rc;
      S->last_t = t[k0 + k];
      S->done++;
    }
  }
  return TS_EXIT_OK;
}

// A streamed trajectory is parsed on a reader thread, up to NSLOT chunks ahead of the evaluation:
// a ring of slots, filled by the reader and emptied by the main thread in turn.
typedef struct feed_slot {
  double *t, *q, *qd, *qdd, *wrench;  // wrench NULL when the file has none
  size_t got;
  ts_status st;
  char err[1024];
  int full;
} feed_slot;

typedef struct feed {
  ts_traj_reader* rd;
  feed_slot slot[NSLOT];
  int stop;  // the main thread wants no more
  int done;  // the reader has left its loop
  pthread_mutex_t mu;
  pthread_cond_t cv;
} feed;

static void* feed_main(void* arg) {
  feed* F = arg;
  for (int b = 0;; b = (b + 1) % NSLOT) {
    feed_slot* S = &F->slot[b];
    pthread_mutex_lock(&F->mu);
    while (S->full && !F->stop) pthread_cond_wait(&F->cv, &F->mu);
    int stop = F->stop;
    pthread_mutex_unlock(&F->mu);
    if (stop) break;
    S->err[0] = '\0';
    S->st = ts_traj_reader_read_ext(F->rd, CHUNK, &S->got, S->t, S->q, S->qd, S->qdd, S->wrench,
                                    S->err, sizeof S->err);
    pthread_mutex_lock(&F->mu);
    S->full = 1;
    pthread_cond_broadcast(&F->cv);
    pthread_mutex_unlock(&F->mu);
    if (S->st != TS_OK || S->got == 0) break;  // the end, or an error: nothing after it
  }
  pthread_mutex_lock(&F->mu);
  F->done = 1;
  pthread_cond_broadcast(&F->cv);
  pthread_mutex_unlock(&F->mu);
  return NULL;
}

// evaluate every chunk the reader thread parses; the exit code. After an error while the reader
// is blocked in a read (a slow pipe), the reader is left to finish on its own: *abandoned is set
// and the caller must keep rd and its file open (the process exits next).
static int stream(run_state* S, ts_traj_reader* rd, int* abandoned) {
  const ts_cli_run* r = S->r;
  size_t n = (size_t)r->m->n;
  feed* F = calloc(1, sizeof *F);
  if (!F) {
    ts_cli_error("out of memory");
    return TS_EXIT_INTERNAL;
  }
  F->rd = rd;
  int rc = TS_EXIT_OK;
  for (int b = 0; b < NSLOT; b++) {
    feed_slot* sl = &F->slot[b];
    sl->t = malloc(CHUNK * sizeof *sl->t);
    sl->q = malloc(CHUNK * n * sizeof *sl->q);
    sl->qd = malloc(CHUNK * n * sizeof *sl->qd);
    sl->qdd = malloc(CHUNK * n * sizeof *sl->qdd);
    if (ts_traj_reader_has_wrench(rd)) {
      sl->wrench = malloc(CHUNK * 6 * sizeof *sl->wrench);
      if (!sl->wrench) rc = TS_EXIT_INTERNAL;
    }
    if (!sl->t || !sl->q || !sl->qd || !sl->qdd) rc = TS_EXIT_INTERNAL;
  }
  pthread_t th;
  int started = 0;
  if (rc == TS_EXIT_OK) {
    pthread_mutex_init(&F->mu, NULL);
    pthread_cond_init(&F->cv, NULL);
    started = pthread_create(&th, NULL, feed_main, F) == 0;
    if (!started) {
      pthread_cond_destroy(&F->cv);
      pthread_mutex_destroy(&F->mu);
    }
    rc = started ? TS_EXIT_OK : TS_EXIT_INTERNAL;
    if (!started) ts_cli_error("cannot start the reader thread");
  } else {
    ts_cli_error("out of memory");
  }
  for (int b = 0; rc == TS_EXIT_OK; b = (b + 1) % NSLOT) {
    feed_slot* sl = &F->slot[b];
    pthread_mutex_lock(&F->mu);
    while (!sl->full) pthread_cond_wait(&F->cv, &F->mu);
    pthread_mutex_unlock(&F->mu);
    if (sl->st != TS_OK) {
      if (sl->err[0]) fprintf(stderr, "%s\n", sl->err);
      rc = ts_cli_exit_code(sl->st);
      break;
    }
    if (sl->got == 0) break;
    scale(sl->got, r->m->n, r->speed, sl->t, sl->qd, sl->qdd);
    rc = eval_chunk(S, sl->got, sl->t, sl->q, sl->qd, sl->qdd, sl->wrench);
    pthread_mutex_lock(&F->mu);
    sl->full = 0;
    pthread_cond_broadcast(&F->cv);
    pthread_mutex_unlock(&F->mu);
  }
  if (started) {
    // the reader sees stop at once unless it is inside a read, which on a slow pipe may not end:
    // after an error, give it a moment, then leave it
    struct timespec until;
    clock_gettime(CLOCK_REALTIME, &until);
    until.tv_nsec += 100 * 1000 * 1000;
    if (until.tv_nsec >= 1000000000L) until.tv_sec++, until.tv_nsec -= 1000000000L;
    pthread_mutex_lock(&F->mu);
    F->stop = 1;
    pthread_cond_broadcast(&F->cv);
    while (!F->done && rc != TS_EXIT_OK) {
      if (pthread_cond_timedwait(&F->cv, &F->mu, &until) != 0) break;
    }
    int busy = !F->done;
    pthread_mutex_unlock(&F->mu);
    if (busy && rc != TS_EXIT_OK) {
      // do not wait for a read that may never end; the buffers stay with the reader
      pthread_detach(th);
      *abandoned = 1;
      ts_cli_reader_abandoned = 1;
      return rc;
    }
    pthread_join(th, NULL);
    pthread_cond_destroy(&F->cv);
    pthread_mutex_destroy(&F->mu);
  }
  for (int b = 0; b < NSLOT; b++) {
    free(F->slot[b].t), free(F->slot[b].q), free(F->slot[b].qd), free(F->slot[b].qdd);
    free(F->slot[b].wrench);
  }
  free(F);
  return rc;
}

int ts_cli_run_traj(const ts_cli_run* r, const char* traj_path) {
  char err[1024];
  err[0] = 0;
  const ts_model* m = r->m;
  size_t n = (size_t)m->n;
  run_state S = {r, strcmp(traj_path, "-") == 0 ? "<stdin>" : traj_path, NULL, NULL, NULL, 0, 0.0};
  ts_traj_reader* rd = NULL;
  ts_traj* tr = NULL;
  int rc = TS_EXIT_OK, abandoned = 0;
  ts_status st = TS_OK;

  FILE* tf = strcmp(traj_path, "-") == 0 ? stdin : fopen(traj_path, "r");
  if (!tf) {
    fprintf(stderr, "%s: error: cannot open trajectory: %s\n", traj_path, strerror(errno));
    return TS_EXIT_INPUT;
  }
  S.w = ts_dyn_ws_create(m);
  S.tau = malloc(CHUNK * n * sizeof(double));
  S.terms = malloc(CHUNK * TS_TERM_COUNT * n * sizeof(double));
  if (!S.w || !S.tau || !S.terms) goto nomem;
  st = ts_traj_reader_open(&rd, tf, S.tname, m, err, sizeof err);
  if (st != TS_OK) goto fail;
  if (r->has_wrench) *r->has_wrench = ts_traj_reader_has_wrench(rd);

  if (ts_traj_reader_complete(rd)) {
    // stream: memory does not grow with the trajectory's length
    if (r->on_open && (rc = r->on_open(r->ctx)) != 0) goto done;
    rc = stream(&S, rd, &abandoned);
  } else {
    // velocities or accelerations come from a spline over the whole trajectory
    st = ts_traj_reader_load(rd, &tr, err, sizeof err);
    if (st != TS_OK) goto fail;
    ts_traj_scale_speed(tr, r->speed);
    if (r->on_open && (rc = r->on_open(r->ctx)) != 0) goto done;
    rc = eval_chunk(&S, tr->ns, tr->t, tr->q, tr->qd, tr->qdd, tr->wrench);
  }
  goto done;

fail:
  if (err[0]) fprintf(stderr, "%s\n", err);
  rc = ts_cli_exit_code(st);
  goto done;
nomem:
  ts_cli_error("out of memory");
  rc = TS_EXIT_INTERNAL;
done:
  if (!abandoned) {
    ts_traj_reader_close(rd);
    if (tf != stdin) fclose(tf);
  }
  ts_traj_destroy(tr);
  free(S.tau), free(S.terms);
  ts_dyn_ws_destroy(S.w);
  return rc;
}

int ts_cli_load_model(ts_model** m, const char* path, const ts_cli_common* c) {
  char err[1024];
  ts_status st = ts_model_load_with(m, path, c ? &c->load : NULL, err, sizeof err);
  if (st != TS_OK) {
    fprintf(stderr, "%s\n", err);
    return ts_cli_exit_code(st);
  }
  if ((*m)->warnings) fputs((*m)->warnings, stderr);
  return TS_EXIT_OK;
}

int ts_cli_load_budget(ts_budget** b, const char* path, const ts_model* m) {
  *b = NULL;
  if (!path) return TS_EXIT_OK;
  char err[1024];
  ts_status st = ts_budget_load(b, path, m, err, sizeof err);
  if (st != TS_OK) {
    fprintf(stderr, "%s\n", err);
    return ts_cli_exit_code(st);
  }
  return TS_EXIT_OK;
}

static int has_suffix(const char* s, const char* suf) {
  size_t n = strlen(s), k = strlen(suf);
  return n >= k && strcmp(s + n - k, suf) == 0;
}

ts_status ts_cli_load_traj_or_task(ts_traj** tr, ts_waypoints** task, const char* path,
                                   const ts_model* m, char* err, size_t err_sz) {
  *tr = NULL;
  *task = NULL;
  if (!has_suffix(path, ".yaml") && !has_suffix(path, ".yml")) {
    return ts_traj_load(tr, path, m, err, err_sz);
  }
  ts_waypoints* w = NULL;
  ts_status st = ts_waypoints_load(&w, path, err, err_sz);
  if (st != TS_OK) return st;
  for (int j = 0; j < m->n && j < w->ndof; j++) {
    if (w->ndof != m->n || strcmp(w->names[j], m->joints[j].name) != 0) break;
    if (j == m->n - 1) goto names_ok;
  }
  {
    size_t len = (size_t)snprintf(err, err_sz,
                                  "%s:%d:%d: error: joints: a design study's task lists the "
                                  "model's joints in the model's order (",
                                  path, w->joints_line, w->joints_col);
    for (int j = 0; j < m->n && len < err_sz; j++) {
      len += (size_t)snprintf(err + len, err_sz - len, "%s%s", j ? ", " : "", m->joints[j].name);
    }
    if (len < err_sz) snprintf(err + len, err_sz - len, ")");
  }
  ts_waypoints_destroy(w);
  return TS_ERR_INPUT;
names_ok:
  if (w->ncart == 0) {
    st = ts_waypoints_generate(w, tr, err, err_sz);
    ts_waypoints_destroy(w);
    return st;
  }
  ts_task* t = NULL;
  st = ts_task_create(&t, w, m, err, err_sz);
  if (st == TS_OK) {
    st = ts_task_solve(t, m, tr, err, err_sz);
    if (st == TS_OK) ts_cli_warn_free_joints(t, w);
  }
  ts_task_destroy(t);
  if (st != TS_OK) {
    // the start design is the model as given: it must reach the task
    size_t len = strlen(err);
    if (st == TS_ERR_INPUT && len + 80 < err_sz) {
      snprintf(err + len, err_sz - len,
               " (for the model as given, where the search starts: it must reach the task)");
    }
    ts_waypoints_destroy(w);
    return st;
  }
  *task = w;
  return TS_OK;
}

void ts_cli_warn_free_joints(const ts_task* t, const ts_waypoints* spec) {
  int at = -1, f = ts_task_free_joints(t, &at);
  if (f <= 0 || at < 0) return;
  fprintf(stderr,
          "%s:%d:%d: warning: waypoint %d leaves %d joint%s free (the tool pose it gives fixes "
          "fewer): the pose found depends on the inverse kinematics' seed; give rpy, or joint "
          "positions, to fix %s\n",
          spec->source ? spec->source : "task", spec->line[at], spec->col[at], at + 1, f,
          f == 1 ? "" : "s", f == 1 ? "it" : "them");
}
