// torquesize: numeric model fields addressed by path, for the optimiser and what-if sweeps.
//
// A path names one number of a model the way its YAML spells it, with [k] for an element of a
// list, plus three design shorthands:
//
//   <joint>.length       the length of the joint's link segment (m), see below
//   <joint>.mass         the link's mass (kg); an error for a link with a density (vary
//                        <joint>.link.density instead: then the mass follows the length) or a
//                        tube (vary its dimensions)
//   <joint>.outer_diameter  <joint>.wall   a tube link's dimensions (m): mass, COM, inertia and
//                        bending stiffness follow
//   <joint>.add[k].mass  <joint>.add[k].com[i]   a mounted body's mass (kg) and COM (m)
//   payload.mass         the payload's mass; its inertia scales with it (below)
//   <joint>.dh.a  <joint>.dh.alpha  <joint>.dh.d  <joint>.dh.theta    (dh joints; mdh.* likewise)
//   <joint>.origin.xyz[k]  <joint>.origin.rpy[k]  <joint>.axis[k]     (origin joints)
//   <joint>.link.mass  <joint>.link.com[k]  <joint>.link.inertia[k]  <joint>.link.density
//   <joint>.spring.stiffness  <joint>.spring.rest  <joint>.friction.viscous
//   <joint>.friction.coulomb  <joint>.actuator.peak  .continuous  .max_speed  .gear_ratio
//   .rotor_inertia  .efficiency  .mass  <joint>.actuator.envelope[k][l]
//   gravity[k]  payload.mass  payload.com[k]  payload.inertia[k]  tool.xyz[k]  tool.rpy[k]
//   external.force[k]  external.moment[k]   (setting one makes the model's wrench given)
//
// A first part that names a joint is that joint, even where a joint is called "payload", "tool"
// or "gravity". Angles are in radians. An absent actuator limit reads as NAN; setting it makes it
// present. link.com and link.inertia of a link with a `shape` are refused (the shape derives them).
//
// Lengths. A joint's link segment is the one of SPEC.md "Kinematics conventions": for a dh joint it
// is (a, d) of the joint itself, for an mdh or origin joint it runs to the next joint's origin,
// i.e. the next joint's (a, d) (mdh) or xyz (origin), or tool.xyz for the last joint. Setting a
// length scales those fields by new / old length, so the segment keeps its direction; `shape`
// COMs and inertias (and, with a density, the mass) follow in ts_model_update(). A segment of zero
// length (PUMA 560 j1: dh a = d = 0) has no direction to scale: its length path is refused, vary
// its dh.a or dh.d. The length of an mdh/origin joint followed by a dh joint is refused too (that
// segment is zero by definition).
//
// Scaling rules (SPEC.md "Design studies that stay physical"), applied by ts_path_set() and so by
// the optimiser, the sweep and montecarlo alike; ts_path.rule names the rule where one applies:
//   - <joint>.length of a link given by mass, com and inertia (no shape): the link is stretched
//     along its segment about the link frame's origin (an end of the segment) by k = L / L0: the
//     COM's component along the segment scales by k, and with the second moment
//     S = tr(I)/2 1 - I, S' = A S A (A = 1 + (k - 1) e e', e along the segment), I' = tr(S') 1 -
//     S': the inertia across the segment grows as L^2 (a rod's m L^2/12 becomes m (kL)^2/12), about
//     it it stays. Bodies mounted with `add` move along the segment the same way (their own
//     inertia stays), whatever the link's form.
//   - <joint>.mass of a link given by mass, com and inertia: the inertia scales by m / m0 (the
//     same shape in a denser material); the COM stays. A link of mass 0 keeps its inertia.
//   - payload.mass: the payload's inertia scales by m / m0 likewise (0 kg: no inertia).
// The raw fields (<joint>.link.mass, payload.inertia[k], ...) set only themselves.
//
// Setting changes the as-given fields only; call ts_model_update() after the last set (it does
// not allocate), or use ts_model_set_path(), which does.
#ifndef TORQUESIZE_PATH_H
#define TORQUESIZE_PATH_H

#include <stddef.h>

#include "torquesize/export.h"
#include "torquesize/model.h"
#include "torquesize/status.h"

#ifdef __cplusplus
extern "C" {
#endif

#define TS_PATH_MAX 160  // bytes of a path's text, including the terminating NUL

typedef enum ts_path_kind {
  TS_PATH_JOINT_FIELD,  // a double of joints[joint] at byte offset `offset`
  TS_PATH_MODEL_FIELD,  // a double of the ts_model at byte offset `offset`
  TS_PATH_LENGTH,       // <joint>.length
  TS_PATH_MASS,         // <joint>.mass (link.mass)
  TS_PATH_KIND_COUNT
} ts_path_kind;

// A path resolved against a model (and valid for any model of the same structure: joints,
// kinematics forms, shapes and envelope sizes). Plain data; get and set are O(1).
typedef struct ts_path {
  char text[TS_PATH_MAX];  // the path as given
  ts_path_kind kind;
  int joint;         // joint index, -1 for a model field
  size_t offset;     // *_FIELD: byte offset of the double in ts_joint or ts_model
  int angle;         // 1 when the value is an angle (rad): YAML may give "NUMBER deg"
  int gear;          // 1 for actuator.gear_ratio (setting it marks the ratio as given)
  const char* rule;  // the scaling rule setting it applies (static text, see above), or NULL
  int geometry;      // 1 when setting it moves the tool for given joint positions (a length, a
                     // dh, mdh or origin field, an axis, the tool frame)
} ts_path;

// Resolve path against m. TS_ERR_INPUT for an unknown path or one the model cannot vary, with a
// message (no file position, no "error:" prefix) in err (may be NULL); TS_ERR_USAGE for NULLs.
TS_API ts_status ts_path_parse(ts_path* out, const ts_model* m, const char* path, char* err,
                               size_t err_sz);

// The value at p, from the as-given fields (no ts_model_update() needed); NAN for an absent limit.
TS_API double ts_path_get(const ts_model* m, const ts_path* p);

// Set the value at p (as-given fields only; call ts_model_update() afterwards). TS_ERR_INPUT when
// v is not finite or a length must be scaled from a segment that is now zero (and v is not 0).
TS_API ts_status ts_path_set(ts_model* m, const ts_path* p, double v);

// One-call forms: resolve and read; resolve, set and ts_model_update() (whose message, naming
// the joint, goes to err). TS_ERR_INPUT for an unknown path (the model is then unchanged) or a
// value the model refuses (then the model holds the value but its derived fields are stale:
// set a valid value before using it).
TS_API ts_status ts_model_get_path(const ts_model* m, const char* path, double* out);
TS_API ts_status ts_model_set_path(ts_model* m, const char* path, double v, char* err,
                                   size_t err_sz);

#ifdef __cplusplus
}
#endif

#endif  // TORQUESIZE_PATH_H
