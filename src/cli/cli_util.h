// torquesize CLI (private): argument helpers, atomic output files, messages.
#ifndef TS_CLI_UTIL_H
#define TS_CLI_UTIL_H

#include <stdio.h>

#include "torquesize/torquesize.h"

// exit codes of SPEC.md
enum { TS_EXIT_OK = 0, TS_EXIT_LIMIT = 1, TS_EXIT_INPUT = 2, TS_EXIT_INTERNAL = 3 };

// exit code for a library status
int ts_cli_exit_code(ts_status s);

// print "torquesize: error: ..." to stderr
void ts_cli_error(const char* fmt, ...) __attribute__((format(printf, 1, 2)));

// On SIGINT, SIGTERM, SIGHUP and SIGPIPE remove the temporary files of open outputs, then die
// of the signal as usual.
void ts_cli_install_signal_cleanup(void);

// An output file written to a temporary name beside its target and renamed on commit, so that
// no partial file is ever seen; "-" is standard output.
// A symbolic link is followed (its target is replaced); a device or FIFO (/dev/null) is written
// directly, as it cannot be renamed over. The file gets the permissions a new file would get
// (or those of the file it replaces).
typedef struct ts_out {
  FILE* f;
  char* path;  // target path, NULL for standard output
  char* tmp;   // temporary path, NULL when writing directly
  char* buf;   // stdio buffer of this output
} ts_out;

#define TS_OUT_BUF (1 << 16)

// 0 on success; on failure prints a message and returns -1.
int ts_out_open(ts_out* o, const char* path);
// flush, close and rename into place; 0 on success; otherwise (a full disk, a read-only folder)
// prints the reason, removes the temporary file and leaves the target as it was: exit code 2
int ts_out_commit(ts_out* o);
// close and remove the temporary file; accepts an unopened ts_out
void ts_out_abort(ts_out* o);
// a writer into o failed: abort it and print why; the exit code (2 when the file or disk refused
// the bytes, 3 when there was something the writer could not write)
int ts_out_fail(ts_out* o);

// The shortest text of x that reads back to the same double ("0.1", "1.2e-7"), written to buf
// (>= 32 bytes, NUL-terminated); returns its length. (fmt_double.cc, by {fmt}'s Dragonbox)
int ts_fmt_double(char* buf, double x);

// width of the joint-name column of a table: the longest name, at least 12
int ts_cli_name_width(const ts_model* m);

// seconds on the monotonic clock; the order of two doubles for qsort (for benchmarks)
double ts_cli_now(void);
int ts_cli_cmp_double(const void* a, const void* b);

// parse a positive finite number; 0 on success
int ts_parse_positive(const char* s, double* out);

// a whole decimal number (no sign, no blanks) in [lo, hi] into out; 0 on success
int ts_cli_parse_count(const char* s, unsigned long long lo, unsigned long long hi,
                       unsigned long long* out);

// --shard K/N: two whole numbers into k and n; 0 on success, -1 when it is not K/N with
// N >= 1, -2 when K >= N (k and n are then set)
int ts_cli_parse_shard(const char* s, size_t* k, size_t* n);

// the values of a repeated option opt (as "--vary") taken out of argv: vals (nvals) in order
// and the other arguments in rest (nrest, argv[0] first), both allocated (free them) and NULL
// terminated. TS_EXIT_OK, or TS_EXIT_INPUT after printing "OPT needs a value FORM" and usage
// when a value is missing or empty, TS_EXIT_INTERNAL when out of memory (nothing to free).
int ts_cli_take_repeated(int argc, char** argv, const char* opt, const char* form,
                         const char* usage, const char*** vals, int* nvals, char*** rest,
                         int* nrest);

// Options several commands share: --speed S, --method le|rne, --margin F, --by mass|price, and
// how the model is loaded: --tip LINK, --effort-as peak|continuous, --actuators YAML.
typedef struct ts_cli_common {
  double speed;          // 1 unless given
  ts_method method;      // le unless given
  double margin;         // NAN unless given (then in [0, 1))
  ts_select_by by;       // mass unless given
  ts_load_options load;  // all unset unless given
} ts_cli_common;

// the letters of the model-loading options, for ts_cli_spec.common
#define TS_CLI_MODEL_OPTS "tea"

// their lines in a command's usage, a section of its own
#define TS_CLI_MODEL_USAGE                                                                     \
  "model loading:\n"                                                                           \
  "  --tip LINK                   URDF: the tip link of the chain (where the tree branches)\n" \
  "  --effort-as peak|continuous  URDF: what <limit effort> is (default peak)\n"               \
  "  --actuators YAML             overlay: gear ratios, rotor inertias, ratings, payload\n"

ts_cli_common ts_cli_common_defaults(void);

// the margin in force: --margin, else the budget's (budget may be NULL), else 0
double ts_cli_margin(const ts_cli_common* c, const ts_budget* budget);

// x > 0 cut (not rounded) to `digits` significant digits, so that the printed factor of a speed
// search still passes when it is pasted back
double ts_cli_round_down(double x, int digits);

// with --by price, a catalogue needs a price somewhere: 0, or -1 after a message (exit 2)
int ts_cli_check_priced(const ts_catalog* cat, ts_select_by by);

// If argv[*i] is one of the shared options whose letter is in `allowed` ('s'peed, 'm'ethod,
// mar'g'in, 'b'y, 't'ip, 'e'ffort-as, 'a'ctuators), read it and its value, advancing *i: returns 1.
// Returns 0 for any other argument, -1 after printing why the value is bad (exit 2).
int ts_cli_common_option(int argc, char** argv, int* i, const char* allowed, ts_cli_common* c);

// A command's arguments: -h/--help, the shared options in `common`, options with a value
// (`valued`, NULL-terminated by name), flags, and positional arguments.
typedef struct ts_cli_valued {
  const char* name;    // "-o", "--budget", ...
  const char** value;  // where its value goes
} ts_cli_valued;

typedef struct ts_cli_flag {
  const char* name;  // "--terms"
  int* set;          // set to 1 when given
} ts_cli_flag;

typedef struct ts_cli_spec {
  const char* usage;            // printed for --help and after usage errors
  const char* common;           // letters of the shared options taken (see ts_cli_common_option)
  const ts_cli_valued* valued;  // NULL-terminated, may be NULL
  const ts_cli_flag* flags;     // NULL-terminated, may be NULL
  const char** positional;      // where the positional arguments go
  int n_positional;             // how many there must be
  const char* what;             // "torque needs MODEL and TRAJ"
} ts_cli_spec;

// Parse argv[1..]: 0 to go on; otherwise the command returns *exit_code (0 after --help, 2
// after a message).
int ts_cli_parse(int argc, char** argv, const ts_cli_spec* spec, ts_cli_common* c, int* exit_code);

// "see `torquesize CMD --help`" for a command's usage text ("usage: torquesize CMD ..."): what a
// usage error prints under its one line, instead of the whole help. A static buffer.
const char* ts_cli_help_hint(const char* usage);

#endif  // TS_CLI_UTIL_H
