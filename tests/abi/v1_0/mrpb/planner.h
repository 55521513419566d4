/*
 * FROZEN COPY: mrpb/planner.h exactly as ABI 1.0 shipped it. Never edit this file.
 *
 * It is the contract that plugins built for ABI 1.0 were compiled against. tests/abi builds a
 * plugin against this copy only (never against core/include) and runs a real episode with it in
 * the current host, so that a host change which breaks an ABI 1.0 binary fails a test;
 * abi_baseline_1.0.dump is this header's ABI as abi-dumper saw it. A later minor version changes
 * core/include/mrpb/planner.h and leaves this file as it is.
 */
/*
 * mrpb/planner.h — the C ABI between the mrpb host and local-planner plugins.
 *
 * This header is the whole contract: a plugin includes it (or planner.hpp) and links nothing of
 * mrpb. It is pure C99 and also compiles as C++.
 *
 * Conventions, for every function below unless its comment says otherwise:
 *  - Units are SI, angles in rad; poses are in the map frame, yaw counter-clockwise (REP 103).
 *  - Every struct begins with `struct_size`, set by whoever fills the struct to sizeof() of the
 *    version it was compiled against. Minor ABI versions only append fields; a reader checks
 *    struct_size before it reads a field added after 1.0. Exceptions: the plain value structs
 *    mrpb_pose2, mrpb_twist2, mrpb_point2 and mrpb_moving_obstacle have no struct_size, because
 *    they travel in arrays (or inside other structs) whose stride a reader must know without
 *    asking; their layout is frozen for all of ABI 1 and grows only with a new major version.
 *  - No field, parameter or return value has an enum type, whose size is the compiler's choice:
 *    each enum below is a fixed-width typedef (int32_t or uint32_t) plus its named constants.
 *  - Strings are UTF-8 and NUL-terminated. A host extension (mrpb_host.get_extension) or planner
 *    extension (get_extension) is a versioned struct found by an id string; an unknown id gives
 *    NULL, and a struct whose struct_size is below the reader's 1.0 size is treated as absent.
 *  - "Borrowed" means: owned by the caller, valid only for the duration of the call. Copy what
 *    you need to keep.
 *  - Thread rule: one planner instance is never called concurrently; different instances (of the
 *    same or other planners) may be called from different threads at the same time.
 *  - No C++ exception and no longjmp may cross this boundary.
 *
 * Life of an instance, as the host drives it in one episode:
 *   create -> set_param* -> reset(seed) -> { set_global_path? plan }* -> destroy
 * set_param may also be called after reset; it takes effect at the next plan().
 */
#ifndef MRPB_PLANNER_H
#define MRPB_PLANNER_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define MRPB_PLANNER_ABI_MAJOR 1
#define MRPB_PLANNER_ABI_MINOR 0

/* The major version is part of the entry symbol, so a plugin built for another major fails at
 * load time with a clear message instead of misbehaving at run time. MRPB_PLANNER_ENTRY is the
 * function's identifier (define the entry function under it), MRPB_PLANNER_ENTRY_NAME its name
 * as a string, both derived from MRPB_PLANNER_ABI_MAJOR: mrpb_planner_entry_v1 for ABI 1. */
#define MRPB_PLANNER_PASTE_(a, b) a##b
#define MRPB_PLANNER_PASTE(a, b) MRPB_PLANNER_PASTE_(a, b)
#define MRPB_PLANNER_STRING_(x) #x
#define MRPB_PLANNER_STRING(x) MRPB_PLANNER_STRING_(x)
#define MRPB_PLANNER_ENTRY MRPB_PLANNER_PASTE(mrpb_planner_entry_v, MRPB_PLANNER_ABI_MAJOR)
#define MRPB_PLANNER_ENTRY_NAME MRPB_PLANNER_STRING(MRPB_PLANNER_ENTRY)

#if defined(_WIN32)
#define MRPB_PLUGIN_EXPORT __declspec(dllexport)
#else
#define MRPB_PLUGIN_EXPORT __attribute__((visibility("default")))
#endif

/* ---- status codes ------------------------------------------------------------------------ */

typedef int32_t mrpb_status;
enum {
  MRPB_STATUS_OK = 0,
  /* plan(): no admissible command this period; the host stops the robot and goes on. */
  MRPB_STATUS_NO_COMMAND = 1,
  /* set_param(): the key is not in the planner's schema. */
  MRPB_STATUS_UNKNOWN_PARAM = 2,
  /* An argument is malformed or a value is outside its declared range. */
  MRPB_STATUS_INVALID_ARGUMENT = 3,
  /* The planner cannot go on; the host ends the episode as "planner error". */
  MRPB_STATUS_ERROR = 4
};

/* ---- parameters -------------------------------------------------------------------------- */

typedef int32_t mrpb_param_kind;
enum {
  MRPB_PARAM_BOOL = 0,
  MRPB_PARAM_INT = 1,
  MRPB_PARAM_DOUBLE = 2,
  MRPB_PARAM_CHOICE = 3 /* one string out of `choices` */
};

/* A declared parameter. Static data of the plugin: valid until the library is unloaded. */
typedef struct mrpb_param_info {
  uint32_t struct_size;
  const char* key; /* unique within the planner, [a-z0-9_.]+ */
  mrpb_param_kind kind;
  double default_value; /* BOOL: 0/1; INT: integral; CHOICE: index into choices */
  double min_value;     /* INT, DOUBLE: inclusive bounds; ignored otherwise */
  double max_value;
  const char* unit;           /* "m/s", "rad", "" when dimensionless */
  const char* help;           /* one sentence */
  const char* const* choices; /* CHOICE: choice_count strings; NULL otherwise */
  uint32_t choice_count;
} mrpb_param_info;

/* A typed value. For CHOICE, `choice` holds the chosen string (borrowed for the call). */
typedef struct mrpb_param_value {
  uint32_t struct_size;
  mrpb_param_kind kind;
  int32_t boolean;
  int64_t integer;
  double real;
  const char* choice;
} mrpb_param_value;

/* ---- geometry and views ------------------------------------------------------------------ */

/* A value struct without struct_size (see the conventions): layout frozen for ABI 1. */
typedef struct mrpb_pose2 {
  double x, y, theta;
} mrpb_pose2;

/* Body-frame velocity; vy is 0 for the differential-drive robots of this ABI version. A value
 * struct without struct_size: layout frozen for ABI 1. */
typedef struct mrpb_twist2 {
  double vx, vy, omega;
} mrpb_twist2;

/* Costmap values, as costmap_2d. The host's local costmap holds only FREE, LETHAL and UNKNOWN:
 * like MRPB's local costmap it has no inflation layer, so INSCRIBED never appears in it and a
 * planner measures its own clearance to LETHAL cells; cells no sensor has seen yet are UNKNOWN. */
#define MRPB_COST_FREE 0
#define MRPB_COST_INSCRIBED 253
#define MRPB_COST_LETHAL 254
#define MRPB_COST_UNKNOWN 255

/* A borrowed costmap: row-major, data[my * width + mx], cell (0, 0) has its corner at origin.
 * Cell (mx, my) covers [origin_x + mx*res, origin_x + (mx+1)*res) and likewise in y. */
typedef struct mrpb_costmap_view {
  uint32_t struct_size;
  uint32_t width, height;
  double resolution;
  double origin_x, origin_y;
  const uint8_t* data;
} mrpb_costmap_view;

/* A borrowed laser scan; ranges[i] is at angle sensor_pose.theta + angle_min + i*angle_increment.
 * A beam without a return within range_max holds +infinity, one closer than range_min -infinity
 * (REP 117). sensor_pose is the laser's pose in the map frame: the robot's centre (the laser is
 * mounted there) at the pose the host believes, i.e. observation.pose; with pose noise the
 * ranges were cast from the true pose. */
typedef struct mrpb_scan_view {
  uint32_t struct_size;
  uint32_t count;
  double angle_min, angle_increment;
  double range_min, range_max;
  mrpb_pose2 sensor_pose;
  const float* ranges;
} mrpb_scan_view;

/* A borrowed sequence of poses (count may be 0, then poses may be NULL). */
typedef struct mrpb_path_view {
  uint32_t struct_size;
  uint32_t count;
  const mrpb_pose2* poses;
} mrpb_path_view;

/* A tracked moving obstacle (e.g. a pedestrian) as a disc with a constant-velocity estimate.
 * Travels in an array: no struct_size, layout frozen for ABI 1. */
typedef struct mrpb_moving_obstacle {
  double x, y;   /* centre, map frame */
  double vx, vy; /* m/s, map frame */
  double radius; /* m */
} mrpb_moving_obstacle;

/* The robot, fixed for the life of an instance. Filled by the host; see mrpb_robot_default(). */
typedef struct mrpb_robot {
  uint32_t struct_size;
  double radius;            /* circular footprint, m */
  double max_vx, min_vx;    /* m/s; min_vx < 0 allows reversing */
  double max_omega;         /* rad/s, symmetric */
  double acc_vx, acc_omega; /* magnitude limits, m/s^2 and rad/s^2 */
  double control_period;    /* s between two plan() calls */
} mrpb_robot;

/* What the planner sees at one control step. Borrowed for the duration of plan(). */
typedef struct mrpb_observation {
  uint32_t struct_size;
  double time;                     /* simulated time, s */
  mrpb_pose2 pose;                 /* the pose the host believes (ground truth without noise) */
  mrpb_twist2 velocity;            /* measured body-frame velocity */
  mrpb_pose2 goal;                 /* the episode's goal */
  mrpb_costmap_view local_costmap; /* rolling window around the robot */
  mrpb_scan_view scan;
  mrpb_path_view global_path; /* the latest global plan, pruned to start near the robot */
  uint32_t moving_obstacle_count;
  const mrpb_moving_obstacle* moving_obstacles; /* NULL when count is 0 */
} mrpb_observation;

/* The command a planner returns; the host validates it (NaN, inf, beyond limits). */
typedef struct mrpb_command {
  uint32_t struct_size;
  mrpb_twist2 velocity;
} mrpb_command;

/* ---- host services ----------------------------------------------------------------------- */

/* What the host offers a planner, passed to create(). Owned by the host; the pointer stays
 * valid from create() until destroy() returns, so a planner may keep it. Every service is an
 * extension found by id, so that a new one never needs a new major version. */
typedef struct mrpb_host mrpb_host;

struct mrpb_host {
  uint32_t struct_size;
  void* host_data; /* the host's own; a planner never reads or changes it */
  /* The host extension called `id` (an MRPB_HOST_EXT_* string), or NULL when the host has none
   * by that id. The struct is the host's, valid until destroy(). Any thread. Never NULL. */
  const void* (*get_extension)(const mrpb_host* host, const char* id);
};

typedef int32_t mrpb_log_level;
enum { MRPB_LOG_DEBUG = 0, MRPB_LOG_INFO = 1, MRPB_LOG_WARNING = 2, MRPB_LOG_ERROR = 3 };

/* Log lines with levels. Plugins should log through here rather than print, so that suite
 * output stays readable: the host tags each line with the episode's key (planner, scenario/test,
 * seed) and drops those below its threshold. */
#define MRPB_HOST_EXT_LOG "mrpb.host.log.v1"

typedef struct mrpb_host_log {
  uint32_t struct_size;
  /* Writes one line; `message` is borrowed for the call. Thread-safe. */
  void (*log)(const mrpb_host* host, mrpb_log_level level, const char* message);
} mrpb_host_log;

/* Which episode an instance is in: cheap to read, for a planner's own logs or caches. */
#define MRPB_HOST_EXT_EPISODE "mrpb.host.episode.v1"

typedef struct mrpb_episode_info {
  uint32_t struct_size;
  uint64_t seed;        /* the seed of the latest reset(); 0 before the first one */
  const char* key;      /* the host's label of the episode, as its log lines carry it */
  const char* scenario; /* the scenario's name, "" when the episode has none (a bare map) */
  const char* test;     /* the test's name within the scenario, "" when none */
} mrpb_episode_info;

typedef struct mrpb_host_episode {
  uint32_t struct_size;
  /* The current episode: owned by the host, valid until the next reset() or destroy(). The host
   * updates it before it calls reset(), so reset() sees the new episode. Same thread as plan(). */
  const mrpb_episode_info* (*current)(const mrpb_host* host);
} mrpb_host_episode;

/* A monotonic clock, for compute budgets (an anytime planner that stops refining when its time
 * is up). Commands that depend on it depend on the machine and its load: the same seed then no
 * longer gives the same episode. A planner that wants deterministic episodes must not let its
 * commands depend on it (timing its own phases for statistics is fine). */
#define MRPB_HOST_EXT_CLOCK "mrpb.host.clock.v1"

typedef struct mrpb_host_clock {
  uint32_t struct_size;
  /* Seconds since an arbitrary origin fixed for the process; never decreases. Thread-safe. */
  double (*now)(const mrpb_host* host);
} mrpb_host_clock;

/* ---- the planner ------------------------------------------------------------------------- */

typedef struct mrpb_planner mrpb_planner; /* opaque instance, owned by the plugin */

typedef struct mrpb_planner_descriptor mrpb_planner_descriptor;

struct mrpb_planner_descriptor {
  uint32_t struct_size;
  uint32_t abi_major; /* MRPB_PLANNER_ABI_MAJOR the plugin was built with */
  uint32_t abi_minor;

  const char* id;      /* unique across plugins, [a-z0-9_]+, e.g. "teb_ipopt" */
  const char* name;    /* human-readable */
  const char* version; /* the planner's own version, e.g. "1.2.0" */
  const char* summary; /* one sentence */

  uint32_t param_count;
  const mrpb_param_info* params; /* param_count entries, static */

  /* Creates an instance with every parameter at its default. `robot` is borrowed for the call
   * (copy it); `host` stays valid until destroy() (keep the pointer). Returns NULL on failure.
   * Any thread. */
  mrpb_planner* (*create)(const mrpb_planner_descriptor* self, const mrpb_robot* robot,
                          const mrpb_host* host);

  /* Destroys an instance; NULL is a no-op. */
  void (*destroy)(mrpb_planner* planner);

  /* Sets one declared parameter; `value->kind` equals the declared kind (the host converts and
   * range-checks). Returns OK, UNKNOWN_PARAM or INVALID_ARGUMENT. */
  mrpb_status (*set_param)(mrpb_planner* planner, const char* key, const mrpb_param_value* value);

  /* Starts a new episode: forgets all state of the previous one. `seed` drives every random
   * choice, so the same seed and inputs give the same commands. */
  mrpb_status (*reset)(mrpb_planner* planner, uint64_t seed);

  /* Hands over a new global plan (the whole plan from near the robot to the goal); `path` is
   * borrowed for the call. Called after each global replan, before the next plan(). */
  mrpb_status (*set_global_path)(mrpb_planner* planner, const mrpb_path_view* path);

  /* Computes the command for this control period into `command` (preset by the host to zero
   * velocity with struct_size set). `observation` is borrowed for the call. The host times
   * this call. Returns OK, NO_COMMAND (robot stops) or ERROR (episode ends). */
  mrpb_status (*plan)(mrpb_planner* planner, const mrpb_observation* observation,
                      mrpb_command* command);

  /* A description of the last non-OK status, or "" if none. Owned by the instance, valid until
   * the next call on it. Never NULL. */
  const char* (*last_error)(mrpb_planner* planner);

  /* Optional capabilities by id (e.g. MRPB_EXT_STATS); returns a static struct, or NULL when
   * unsupported. The returned pointer is valid until the library is unloaded. */
  const void* (*get_extension)(mrpb_planner* planner, const char* id);

  /* What the planner uses and can do, for catalogues and reports: a NULL-terminated array of
   * static strings (MRPB_FEATURE_* or the plugin's own, [a-z0-9-]+), or NULL for none. Valid
   * until the library is unloaded. */
  const char* const* features;
};

/* Features a descriptor may list. A planner lists what it truly uses, so that a reader can tell
 * which inputs a comparison exercised. */
#define MRPB_FEATURE_HOLONOMIC "holonomic"                   /* commands vy != 0 */
#define MRPB_FEATURE_USES_COSTMAP "uses-costmap"             /* reads local_costmap */
#define MRPB_FEATURE_USES_SCAN "uses-scan"                   /* reads scan */
#define MRPB_FEATURE_USES_GLOBAL_PATH "uses-global-path"     /* follows the global path */
#define MRPB_FEATURE_TRACKS_PEDESTRIANS "tracks-pedestrians" /* reads moving_obstacles */
#define MRPB_FEATURE_RANDOMIZED "randomized"                 /* commands depend on the seed */

/* The entry function every plugin exports under MRPB_PLANNER_ENTRY_NAME. Returns the
 * index-th planner of the library (static, valid until unload), or NULL past the last one.
 * Any thread; must not allocate per call. */
typedef const mrpb_planner_descriptor* (*mrpb_planner_entry_fn)(uint32_t index);

/* ---- extensions -------------------------------------------------------------------------- */

/* Per-call numbers the host records next to each log row (solver iterations, status, cost,
 * sample counts, ...). Read right after each plan(). */
#define MRPB_EXT_STATS "mrpb.stats.v1"

typedef struct mrpb_stats_extension {
  uint32_t struct_size;
  /* Number of statistics; constant for the life of the instance. */
  uint32_t (*count)(mrpb_planner* planner);
  /* The index-th statistic of the last plan(): its name (static string) and value. */
  void (*get)(mrpb_planner* planner, uint32_t index, const char** name, double* value);
} mrpb_stats_extension;

/* What the planner considered at its last plan() call, for viewers (`mrpb view`): named point
 * sets and polylines in the map frame with a style hint. Optional: a planner without it views
 * fine. The host enables collection only when it keeps frames, so that a benchmark run pays
 * nothing; commands must not depend on whether it is enabled. The host caps what it reads
 * (docs/viewer.md): at most 64 items, 20000 points per call in all, names cut at 64 bytes;
 * non-finite points are dropped. */
#define MRPB_EXT_DEBUG_GEOMETRY "mrpb.debug_geometry.v1"

typedef uint32_t mrpb_geometry_kind;
enum {
  MRPB_GEOMETRY_POLYLINES = 0, /* parts of connected points */
  MRPB_GEOMETRY_POINTS = 1     /* separate points; part_ends is ignored */
};

/* How a viewer draws an item; a hint, not a colour. */
typedef uint32_t mrpb_geometry_style;
enum {
  MRPB_STYLE_CANDIDATE = 0, /* one of many options considered: thin, faint */
  MRPB_STYLE_CHOSEN = 1,    /* what the planner commits to this call: bold */
  MRPB_STYLE_REFERENCE = 2, /* a path or tree it works from: medium */
  MRPB_STYLE_TARGET = 3     /* a point it steers toward: a marker */
};

/* A value struct in arrays: no struct_size, layout frozen for ABI 1. */
typedef struct mrpb_point2 {
  double x, y;
} mrpb_point2;

/* One named item; every pointer is owned by the instance (see geometry() below). */
typedef struct mrpb_geometry_item {
  uint32_t struct_size;
  const char* name; /* e.g. "samples", "best"; [a-z0-9_]+ */
  mrpb_geometry_kind kind;
  mrpb_geometry_style style;
  uint32_t point_count;
  const mrpb_point2* points; /* point_count points, map frame, m */
  /* POLYLINES: part_count end indices (exclusive, increasing, the last == point_count); with
   * part_count 0 the points are one polyline. */
  uint32_t part_count;
  const uint32_t* part_ends;
  const double* stamps; /* NULL, or point_count times (s from this call), e.g. TEB's band */
} mrpb_geometry_item;

typedef struct mrpb_debug_geometry {
  uint32_t struct_size;
  uint32_t item_count;
  const mrpb_geometry_item* items;
} mrpb_debug_geometry;

typedef struct mrpb_debug_geometry_extension {
  uint32_t struct_size;
  /* Turns collection on (1) or off (0; the state after create). Called by the host's thread
   * between calls, never during plan(). */
  void (*enable)(mrpb_planner* planner, int32_t on);
  /* The geometry of the last plan() while enabled, or NULL. Owned by the instance, valid until
   * the next plan(), reset(), enable() or destroy() on it. Same thread as plan(). */
  const mrpb_debug_geometry* (*geometry)(mrpb_planner* planner);
} mrpb_debug_geometry_extension;

/* ---- defaults ---------------------------------------------------------------------------- */

/* The MRPB 1.0 paper's robot (Table I), written once: the host's defaults use these too. */
#define MRPB_PAPER_ROBOT_RADIUS 0.17   /* m */
#define MRPB_PAPER_ROBOT_MAX_VX 0.55   /* m/s */
#define MRPB_PAPER_ROBOT_MIN_VX (-0.2) /* m/s */
#define MRPB_PAPER_ROBOT_MAX_OMEGA 1.0 /* rad/s */
#define MRPB_PAPER_ROBOT_ACC_VX 2.5    /* m/s^2 */
#define MRPB_PAPER_ROBOT_ACC_OMEGA 3.2 /* rad/s^2 */
#define MRPB_PAPER_CONTROL_PERIOD 0.2  /* s */

static inline mrpb_robot mrpb_robot_default(void) {
  mrpb_robot r;
  r.struct_size = (uint32_t)sizeof(mrpb_robot);
  r.radius = MRPB_PAPER_ROBOT_RADIUS;
  r.max_vx = MRPB_PAPER_ROBOT_MAX_VX;
  r.min_vx = MRPB_PAPER_ROBOT_MIN_VX;
  r.max_omega = MRPB_PAPER_ROBOT_MAX_OMEGA;
  r.acc_vx = MRPB_PAPER_ROBOT_ACC_VX;
  r.acc_omega = MRPB_PAPER_ROBOT_ACC_OMEGA;
  r.control_period = MRPB_PAPER_CONTROL_PERIOD;
  return r;
}

#ifdef __cplusplus
} /* extern "C" */
#endif

#endif /* MRPB_PLANNER_H */
