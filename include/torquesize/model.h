// torquesize: the robot model (a serial chain of revolute and prismatic joints).
//
// A model is plain data. The loader fills the "as given" fields of every joint and calls
// ts_model_update(), which derives the fixed transforms and the effective inertial parameters
// of every body; code that edits a field (a sweep, the optimiser) calls ts_model_update() again.
// Units are SI throughout; angles in radians.
#ifndef TORQUESIZE_MODEL_H
#define TORQUESIZE_MODEL_H

#include <stddef.h>
#include <stdio.h>

#include "torquesize/drivetrain.h"
#include "torquesize/export.h"
#include "torquesize/status.h"

#ifdef __cplusplus
extern "C" {
#endif

#define TS_NAME_MAX 64      // bytes of a joint or model name, including the terminating NUL
#define TS_ENVELOPE_MAX 32  // points of a torque-speed envelope
#define TS_MAX_DOF 64       // joints in one chain
#define TS_ADD_MAX 8        // bodies mounted on one link (`add:`)

//------------------------------------------------------------------------------------------------
// Enumerations
//------------------------------------------------------------------------------------------------

typedef enum ts_joint_type {
  TS_JOINT_REVOLUTE,   // q in rad, tau in N m
  TS_JOINT_PRISMATIC,  // q in m, tau (a force) in N
  TS_JOINT_COUNT
} ts_joint_type;

// How a joint's transform T (previous link frame -> this link frame) is written.
typedef enum ts_kin_type {
  TS_KIN_DH,      // standard DH: T = Rz(theta + q) Tz(d) Tx(a) Rx(alpha); prismatic Tz(d + q)
  TS_KIN_MDH,     // modified DH: T = Rx(alpha) Tx(a) Rz(theta + q) Tz(d); prismatic Tz(d + q)
  TS_KIN_ORIGIN,  // URDF style: T = Txyz Rz(yaw) Ry(pitch) Rx(roll) R(axis, q); prismatic axis*q
  TS_KIN_COUNT
} ts_kin_type;

// How a link's inertial parameters are given.
typedef enum ts_shape {
  TS_SHAPE_NONE,   // mass, com and inertia given explicitly
  TS_SHAPE_ROD,    // uniform slender rod along the link segment: COM mid-segment, m L^2/12
  TS_SHAPE_POINT,  // point mass at the distal end of the segment, zero inertia
  TS_SHAPE_TUBE,   // hollow tube along the segment (ts_tube): mass, COM and inertia follow
  TS_SHAPE_COUNT
} ts_shape;

// The frame an external wrench's components are given in.
typedef enum ts_ext_frame {
  TS_EXT_BASE,  // base frame axes (the default)
  TS_EXT_TOOL,  // tool frame axes: they turn with the tool
  TS_EXT_COUNT
} ts_ext_frame;

// The material of a tube link: a named one (nominal values, see ts_material_props) or given.
typedef enum ts_material {
  TS_MAT_ALUMINIUM,  // 6061-T6: 2700 kg/m^3, 68.9 GPa
  TS_MAT_STEEL,      // structural steel: 7850 kg/m^3, 210 GPa
  TS_MAT_CARBON,     // standard-grade carbon/epoxy, fibres along the axis: 1600 kg/m^3, 130 GPa
  TS_MAT_CUSTOM,     // {density, youngs_modulus} given
  TS_MAT_COUNT
} ts_material;

//------------------------------------------------------------------------------------------------
// Plain data
//------------------------------------------------------------------------------------------------

// A link made as a hollow circular tube along its segment (SPEC.md "Design studies that stay
// physical"): link: {tube: {outer_diameter: 0.08, wall: 0.004, material: aluminium}}.
// With outer radius ro = D/2 and inner radius ri = ro - wall, over the segment's length L:
//   mass m = rho pi (ro^2 - ri^2) L, COM at the segment's midpoint,
//   about the COM: m (ro^2 + ri^2) / 2 about the segment, m (3 (ro^2 + ri^2) + L^2) / 12 across,
//   bending stiffness E I with the second moment of area I = pi (ro^4 - ri^4) / 4.
typedef struct ts_tube {
  double outer_diameter;  // D (m), > 0
  double wall;            // wall thickness (m), 0 < wall <= D / 2 (D / 2: a solid bar)
  ts_material material;
  double density;         // rho (kg/m^3), from the material
  double youngs_modulus;  // E (Pa), from the material
} ts_tube;

// A rigid body's inertial parameters.
typedef struct ts_inertial {
  double mass;        // kg
  double com[3];      // centre of mass (m), in the owning frame
  double inertia[6];  // ixx iyy izz ixy ixz iyz about the COM, owning frame's axes (kg m^2);
                      // ixy etc. are the tensor's off-diagonal elements (-integral of x y dm),
                      // as in URDF
} ts_inertial;

// Actuator of one joint. Limits are at the joint (output) side; NAN marks an absent limit.
typedef struct ts_actuator {
  double peak;        // largest |tau| allowed (N m or N), NAN when absent
  double continuous;  // largest RMS of tau over a trajectory (N m or N), NAN when absent
  double max_speed;   // largest |qd| (rad/s or m/s), NAN when absent
  int n_envelope;     // points of the torque-speed envelope, 0 when absent
  double envelope[TS_ENVELOPE_MAX][2];  // [speed, torque available], speeds increasing
  double gear_ratio;                    // N: motor turns per joint turn; 1 when absent
  int has_gear_ratio;    // 1 when gear_ratio was given (motor-side torque is then reported)
  double rotor_inertia;  // Jm on the motor side (kg m^2); enters as N^2 Jm qdd
  double efficiency;     // gearbox efficiency in (0, 1]; 1 when absent
  double mass;           // the actuator's own mass (kg), carried by the previous link
} ts_actuator;

// Quantities derived by ts_model_update(); do not set them by hand.
//
// Internally every joint moves about (revolute) or along (prismatic) the z axis of its own
// joint frame F_i: F_i = F_(i-1) X_i Jz(q_i), where X_i is fixed (the previous joint's
// after-motion transform, this joint's before-motion transform and a rotation taking z onto the
// axis). The link frame of SPEC.md is L_i = F_i Y_i. Poses are (R, p): a point x in the child
// frame is R x + p in the parent frame; R is 3 x 3, row-major.
typedef struct ts_joint_derived {
  double X_R[9], X_p[3];    // F_(i-1) (base for i = 0) -> joint frame before the motion
  double Y_R[9], Y_p[3];    // joint frame F_i -> link frame L_i
  double seg0[3], seg1[3];  // link segment endpoints (m), link frame, at q = 0
  double length;            // |seg1 - seg0| (m)
  ts_inertial link;         // the link's inertial parameters after shape, density and tube, with
                            // the bodies mounted on it (`add`), about their joint COM (link frame)
  double tube_mass;         // the tube's own mass (kg), 0 without a tube
  double bending;           // the tube's bending stiffness E I (N m^2), 0 without a tube
  // effective rigid body moved by this joint, in the joint frame F_i: the link, the actuator
  // masses it carries and, for the last joint, the payload
  double mass;    // kg
  double h[3];    // first moment m * c about the origin of F_i (kg m)
  double I_o[9];  // inertia about the origin of F_i (kg m^2) (3 x 3, row-major)
} ts_joint_derived;

typedef struct ts_joint {
  char name[TS_NAME_MAX];  // unique: letters, digits, '_' and '-'
  ts_joint_type type;
  ts_kin_type kin;
  double a, alpha, d, theta;    // dh / mdh parameters (m, rad)
  double xyz[3], rpy[3];        // origin kinematics (m, rad)
  double axis[3];               // origin kinematics: joint axis (normalised on use; not zero)
  ts_inertial link;             // link inertial parameters as given (ignored parts: see shape)
  ts_shape shape;               // with a shape, com and inertia come from the segment
  double density;               // kg/m; with a shape, mass = density * length; NAN when absent
  ts_tube tube;                 // shape TS_SHAPE_TUBE: the tube's dimensions and material
  int n_add;                    // bodies mounted on the link (`add:`), 0 .. TS_ADD_MAX
  ts_inertial add[TS_ADD_MAX];  // (n_add) each in the link frame, like the link itself
  double stiffness, rest;       // joint spring k (N m/rad or N/m) and rest position q_rest
  double viscous, coulomb;      // friction b (N m s/rad or N s/m) and tc (N m or N), joint side
  ts_actuator act;              // the lumped actuator; where a gear, motor or brake is given its
                    // gear_ratio, rotor_inertia (motor + gear input + brake) and efficiency
                    // are derived from them by ts_model_update()
  ts_drivetrain train;  // bearing, gear, brake, motor and drive (drivetrain.h); parts optional
  double range[2];      // travel between the end stops [lo, hi] (rad or m); NAN when not given
  int line, col;        // where the joint was defined in its file (0 when unknown)
  ts_joint_derived dv;  // derived by ts_model_update()
} ts_joint;

// A constant wrench that the tool applies to its surroundings (pressing, polishing, a tool's
// reaction force): YAML `external: {force: [fx, fy, fz], moment: [mx, my, mz], frame: base}`.
// The moment is about the tool frame's origin (the tool point). It adds tau_ext = J(q)' w to the
// joint torques (ts_dyn_external), J the tool point's geometric Jacobian in the base frame, w the
// wrench in base-frame axes: pressing down with 50 N is force [0, 0, -50] in the base frame.
typedef struct ts_external {
  int given;           // 1 when the model or an overlay gave an `external` block
  double force[3];     // N, applied by the tool to its surroundings, in `frame` axes
  double moment[3];    // N m about the tool point, in `frame` axes
  ts_ext_frame frame;  // the axes force and moment are given in (TS_EXT_BASE by default)
} ts_external;

// What a URDF <limit effort> was read as (URDF does not say whether it is a peak or a continuous
// rating).
typedef enum ts_effort_as {
  TS_EFFORT_NONE,        // the model is not from a URDF
  TS_EFFORT_PEAK,        // effort -> actuator.peak (the default)
  TS_EFFORT_CONTINUOUS,  // effort -> actuator.continuous
  TS_EFFORT_COUNT
} ts_effort_as;

typedef struct ts_model {
  char name[TS_NAME_MAX];
  char* source;                     // path the model was loaded from (owned), or NULL
  double gravity[3];                // m/s^2 in the base frame
  int n;                            // number of joints (1 .. TS_MAX_DOF)
  ts_joint* joints;                 // (n), base to tip (owned)
  ts_inertial payload;              // in the tool frame
  double tool_xyz[3], tool_rpy[3];  // last link frame -> tool frame (m, rad)
  char* warnings;          // warnings found at load, each line ending in '\n' (owned), or NULL
  ts_effort_as effort_as;  // for a URDF model, what <limit effort> became
  char* overlay;           // path of the actuator overlay applied (owned), or NULL
  ts_bus bus;              // the DC bus shared by the drives
  ts_external external;    // the constant external wrench at the tool (given = 0: none)
} ts_model;

// How to load a model; zero-initialise and set what you need.
typedef struct ts_load_options {
  const char* tip;         // URDF: the tip link (NULL: the chain must not branch)
  ts_effort_as effort_as;  // URDF: what <limit effort> becomes (NONE means PEAK)
  const char* actuators;   // an actuator overlay YAML to apply after loading, or NULL
} ts_load_options;

//------------------------------------------------------------------------------------------------
// Loading and lifetime
//------------------------------------------------------------------------------------------------

// Load a model from a YAML file (or "-" for standard input). On failure returns TS_ERR_INPUT
// (or TS_ERR_IO / TS_ERR_NOMEM; TS_ERR_USAGE for NULL arguments), sets *out to NULL and writes
// one line "FILE:LINE:COL: error: message" (no trailing newline) into err (err may be NULL).
// Warnings (an inertia breaking the triangle inequality) go to m->warnings. The caller owns
// *out and frees it with ts_model_destroy().
TS_API ts_status ts_model_load(ts_model** out, const char* path, char* err, size_t err_sz);

// ts_model_load() with options (o may be NULL). A tip or effort_as given for a model that is not
// a URDF file is a usage error (TS_ERR_USAGE), as it would be silently ignored otherwise.
TS_API ts_status ts_model_load_with(ts_model** out, const char* path, const ts_load_options* o,
                                    char* err, size_t err_sz);

// Load a model from a URDF file: the chain from the root link to tip (NULL: the chain must not
// branch), revolute/continuous and prismatic joints as origin + axis, fixed joints merged into
// their parent link, the fixed chain after the last joint as the tool frame, <limit effort
// velocity> as actuator peak (or continuous, see effort_as) and max_speed, <dynamics damping
// friction> as friction. A link of the chain without <inertial> is massless, with a warning.
// Errors are "FILE:LINE: error: ...". ts_model_load() calls it for a path ending in ".urdf".
TS_API ts_status ts_model_load_urdf(ts_model** out, const char* path, const char* tip,
                                    ts_effort_as effort_as, char* err, size_t err_sz);

// Apply an actuator overlay (YAML) to a loaded model: per joint (by name) actuator, friction and
// spring fields, and payload, tool, gravity and external (the wrench at the tool: an overlay's
// `external` block replaces the model's whole, missing force or moment being zero); each given
// field replaces the model's, the rest stay. Sets m->overlay. On an error (FILE:LINE:COL) the model
// is unchanged.
//
//   joints:
//     shoulder_pan_joint: {actuator: {gear_ratio: 101, rotor_inertia: 1.1e-5, continuous: 54}}
//   payload: {mass: 3.0, com: [0, 0, 0.05]}
TS_API ts_status ts_model_apply_overlay(ts_model* m, const char* path, char* err, size_t err_sz);

// Load a model from YAML text in memory; fname names it in messages and becomes m->source.
TS_API ts_status ts_model_load_string(ts_model** out, const char* text, size_t len,
                                      const char* fname, char* err, size_t err_sz);

// Free a model; accepts NULL.
TS_API void ts_model_destroy(ts_model* m);

// Allocate a model of n joints with every field at its default (name "model", gravity
// [0 0 -9.81], limits absent, gear ratio 1, efficiency 1, NAN density, z axis, revolute dh).
// NULL on failure.
TS_API ts_model* ts_model_create(int n);

// Deep copy; NULL on failure. The caller owns the copy.
TS_API ts_model* ts_model_clone(const ts_model* m);

// Copy every field of src (as given and derived) into dst, which has the same number of joints,
// without allocating: dst keeps its own source, warnings and overlay strings. For hot loops that
// reset a working copy. TS_ERR_USAGE when the joint counts differ.
TS_API ts_status ts_model_assign(ts_model* dst, const ts_model* src);

// Derive every joint's fixed transforms, segment, shape inertials and effective body.
// Returns TS_ERR_INPUT (message in err, naming the joint) when a value is out of range.
TS_API ts_status ts_model_update(ts_model* m, char* err, size_t err_sz);

// Write m as model YAML (SPEC.md) to f, in each joint's own kinematics form, with only the fields
// that differ from their defaults; it loads back to the same model, every given field bit for
// bit. Numbers are the shortest text that reads back exactly; angles in radians. TS_ERR_INPUT
// (nothing written) for a value that cannot be written (not finite, a name that is not UTF-8),
// TS_ERR_IO when writing fails.
TS_API ts_status ts_model_write_yaml(const ts_model* m, FILE* f);

// Index of the joint called name, or -1.
TS_API int ts_model_joint_index(const ts_model* m, const char* name);

// The mass a joint's actuator adds to the previous link (kg): actuator.mass plus the masses of
// its gear, motor and brake.
TS_API double ts_joint_carried_mass(const ts_joint* j);

// "base" / "tool"; NULL for an out-of-range value.
TS_API const char* ts_ext_frame_name(ts_ext_frame f);

// "aluminium", "steel", "carbon", "custom"; NULL out of range.
TS_API const char* ts_material_name(ts_material mat);
// TS_MAT_COUNT for an unknown name (custom is not a name: it is given by its values).
TS_API ts_material ts_material_parse(const char* name);
// The nominal density (kg/m^3) and Young's modulus (Pa) of a named material; TS_ERR_USAGE for
// TS_MAT_CUSTOM or out of range. Sources in README.md ("Link geometry").
TS_API ts_status ts_material_props(ts_material mat, double* density, double* youngs_modulus);

// Unit of a joint's effort: "N*m" (revolute) or "N" (prismatic).
TS_API const char* ts_joint_effort_unit(ts_joint_type t);

#ifdef __cplusplus
}
#endif

#endif  // TORQUESIZE_MODEL_H
