// torquesize CLI (private): the commands.
#ifndef TS_CLI_H
#define TS_CLI_H

int ts_cmd_torque(int argc, char** argv);
int ts_cmd_bench(int argc, char** argv);
int ts_cmd_check(int argc, char** argv);
int ts_cmd_select(int argc, char** argv);
int ts_cmd_report(int argc, char** argv);
int ts_cmd_optimize(int argc, char** argv);
int ts_cmd_traj(int argc, char** argv);
int ts_cmd_sweep(int argc, char** argv);
int ts_cmd_montecarlo(int argc, char** argv);
int ts_cmd_convert(int argc, char** argv);
int ts_cmd_modes(int argc, char** argv);
int ts_cmd_simulate(int argc, char** argv);
int ts_cmd_stop(int argc, char** argv);
int ts_cmd_worst(int argc, char** argv);
int ts_cmd_reach(int argc, char** argv);

// the table and verdict lines of a stop search (stop, check --stop)
struct ts_model;
struct ts_stop_summary;
void ts_cli_print_stop(const struct ts_model* m, const struct ts_stop_summary* s,
                       const char* traj_path, double margin);

#endif  // TS_CLI_H
