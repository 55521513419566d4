/*
 * pure_pursuit: a small but real local planner written in plain C against mrpb/planner.h alone.
 * It follows the global path with pure pursuit, slows down in front of obstacles that the local
 * costmap shows on the arc it is about to drive, stops short of them, and turns on the spot
 * toward the goal yaw at the end. It is the reference for writing a plugin without C++.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "mrpb/planner.h"

typedef struct pp_params {
  double lookahead;        /* m */
  double max_speed;        /* m/s */
  double slow_distance;    /* m: start slowing when an obstacle is this close along the arc */
  double stop_distance;    /* m: stop when it is this close */
  double rotate_threshold; /* rad: turn on the spot when the carrot is this far off heading */
  double goal_tolerance;   /* m */
  double yaw_gain;         /* 1/s */
} pp_params;

#define PP_ARC_POINTS 16

/* What the last plan() aimed at, for MRPB_EXT_DEBUG_GEOMETRY: the carrot and the arc toward
 * it, up to the free length the costmap allowed. Filled only while the host enables it. */
typedef struct pp_geometry {
  int32_t on;
  mrpb_point2 carrot;
  mrpb_point2 arc[PP_ARC_POINTS];
  uint32_t arc_count;
  int has_carrot;
  mrpb_geometry_item items[2];
  mrpb_debug_geometry view;
} pp_geometry;

struct mrpb_planner {
  mrpb_robot robot;
  pp_params params;
  mrpb_pose2* path;
  uint32_t path_count;
  uint32_t nearest; /* index of the path pose nearest the robot, only moves forward */
  char error[160];
  pp_geometry geometry;
};

static const mrpb_param_info kParams[] = {
    {.struct_size = sizeof(mrpb_param_info),
     .key = "lookahead",
     .kind = MRPB_PARAM_DOUBLE,
     .default_value = 0.6,
     .min_value = 0.1,
     .max_value = 5.0,
     .unit = "m",
     .help = "Distance from the robot to the carrot point on the path."},
    {.struct_size = sizeof(mrpb_param_info),
     .key = "max_speed",
     .kind = MRPB_PARAM_DOUBLE,
     .default_value = 0.5,
     .min_value = 0.05,
     .max_value = 2.0,
     .unit = "m/s",
     .help = "Cruise speed, further capped by the robot's limit."},
    {.struct_size = sizeof(mrpb_param_info),
     .key = "slow_distance",
     .kind = MRPB_PARAM_DOUBLE,
     .default_value = 1.2,
     .min_value = 0.1,
     .max_value = 5.0,
     .unit = "m",
     .help = "Obstacle distance along the arc below which the robot slows down."},
    {.struct_size = sizeof(mrpb_param_info),
     .key = "stop_distance",
     .kind = MRPB_PARAM_DOUBLE,
     .default_value = 0.15,
     .min_value = 0.0,
     .max_value = 2.0,
     .unit = "m",
     .help = "Obstacle distance along the arc below which the robot stops."},
    {.struct_size = sizeof(mrpb_param_info),
     .key = "rotate_threshold",
     .kind = MRPB_PARAM_DOUBLE,
     .default_value = 0.9,
     .min_value = 0.1,
     .max_value = 3.1416,
     .unit = "rad",
     .help = "Heading error to the carrot above which the robot turns in place."},
    {.struct_size = sizeof(mrpb_param_info),
     .key = "goal_tolerance",
     .kind = MRPB_PARAM_DOUBLE,
     .default_value = 0.1,
     .min_value = 0.01,
     .max_value = 1.0,
     .unit = "m",
     .help = "Distance to the goal below which only the yaw is corrected."},
    {.struct_size = sizeof(mrpb_param_info),
     .key = "yaw_gain",
     .kind = MRPB_PARAM_DOUBLE,
     .default_value = 1.5,
     .min_value = 0.1,
     .max_value = 10.0,
     .unit = "1/s",
     .help = "Proportional gain of the final turn on the spot."},
};
#define PP_PARAM_COUNT (sizeof(kParams) / sizeof(kParams[0]))

static double* param_slot(pp_params* p, const char* key) {
  if (strcmp(key, "lookahead") == 0) return &p->lookahead;
  if (strcmp(key, "max_speed") == 0) return &p->max_speed;
  if (strcmp(key, "slow_distance") == 0) return &p->slow_distance;
  if (strcmp(key, "stop_distance") == 0) return &p->stop_distance;
  if (strcmp(key, "rotate_threshold") == 0) return &p->rotate_threshold;
  if (strcmp(key, "goal_tolerance") == 0) return &p->goal_tolerance;
  if (strcmp(key, "yaw_gain") == 0) return &p->yaw_gain;
  return NULL;
}

static double clampd(double v, double lo, double hi) { return v < lo ? lo : (v > hi ? hi : v); }

/* Into [-pi, pi] without a loop: remainder() is exact for any magnitude, where subtracting
 * 2 pi until done never ends for 1e300 (the step is below its precision). */
static double wrap(double a) {
  if (!isfinite(a)) return 0.0;
  return remainder(a, 2.0 * M_PI);
}

static mrpb_planner* pp_create(const mrpb_planner_descriptor* self, const mrpb_robot* robot,
                               const mrpb_host* host) {
  mrpb_planner* p = (mrpb_planner*)calloc(1, sizeof(mrpb_planner));
  uint32_t i;
  (void)self;
  (void)host;
  if (p == NULL) return NULL;
  p->robot = *robot;
  for (i = 0; i < PP_PARAM_COUNT; ++i)
    *param_slot(&p->params, kParams[i].key) = kParams[i].default_value;
  return p;
}

static void pp_destroy(mrpb_planner* p) {
  if (p == NULL) return;
  free(p->path);
  free(p);
}

static mrpb_status pp_set_param(mrpb_planner* p, const char* key, const mrpb_param_value* v) {
  double* slot = param_slot(&p->params, key);
  if (slot == NULL) {
    snprintf(p->error, sizeof p->error, "unknown parameter '%s'", key);
    return MRPB_STATUS_UNKNOWN_PARAM;
  }
  if (v->kind != MRPB_PARAM_DOUBLE) {
    snprintf(p->error, sizeof p->error, "parameter '%s' expects a real number", key);
    return MRPB_STATUS_INVALID_ARGUMENT;
  }
  *slot = v->real;
  return MRPB_STATUS_OK;
}

static mrpb_status pp_reset(mrpb_planner* p, uint64_t seed) {
  (void)seed; /* deterministic: no randomness */
  free(p->path);
  p->path = NULL;
  p->path_count = 0;
  p->nearest = 0;
  p->error[0] = '\0';
  p->geometry.has_carrot = 0;
  p->geometry.arc_count = 0;
  return MRPB_STATUS_OK;
}

static mrpb_status pp_set_global_path(mrpb_planner* p, const mrpb_path_view* path) {
  mrpb_pose2* copy = NULL;
  if (path->count > 0) {
    copy = (mrpb_pose2*)malloc(path->count * sizeof(mrpb_pose2));
    if (copy == NULL) {
      snprintf(p->error, sizeof p->error, "out of memory for a %u-pose path", path->count);
      return MRPB_STATUS_ERROR;
    }
    memcpy(copy, path->poses, path->count * sizeof(mrpb_pose2));
  }
  free(p->path);
  p->path = copy;
  p->path_count = path->count;
  p->nearest = 0;
  return MRPB_STATUS_OK;
}

/* Whether a disc of the robot's radius centred at (x, y) touches a lethal or unknown cell. */
static int disc_blocked(const mrpb_costmap_view* map, double x, double y, double radius) {
  /* In doubles first: a point far off the map, or a huge radius, must not overflow an int. */
  double fr = ceil(radius / map->resolution);
  double fx = floor((x - map->origin_x) / map->resolution);
  double fy = floor((y - map->origin_y) / map->resolution);
  int r, cx, cy, dx, dy;
  if (!(fr >= 0.0 && fr < 1000.0) || !(fx > -1e6 && fx < 1e6) || !(fy > -1e6 && fy < 1e6)) return 0;
  r = (int)fr;
  cx = (int)fx;
  cy = (int)fy;
  for (dy = -r; dy <= r; ++dy) {
    for (dx = -r; dx <= r; ++dx) {
      int mx = cx + dx, my = cy + dy;
      uint8_t c;
      if (dx * dx + dy * dy > r * r) continue;
      if (mx < 0 || my < 0 || mx >= (int)map->width || my >= (int)map->height) continue;
      c = map->data[(size_t)my * map->width + (size_t)mx];
      if (c == MRPB_COST_LETHAL) return 1;
    }
  }
  return 0;
}

/* Free distance along the arc of curvature k from the pose, up to `horizon`. */
static double free_arc_length(const mrpb_costmap_view* map, mrpb_pose2 pose, double k,
                              double radius, double horizon) {
  double step = map->resolution, s;
  /* A bounded walk: no cells, or more than 10^5 steps to the horizon, means nothing to check. */
  if (map->data == NULL || !(step > 0.0) || !(horizon / step < 1e5)) return horizon;
  for (s = step; s <= horizon; s += step) {
    double th = pose.theta + k * s, x, y;
    if (fabs(k) < 1e-9) {
      x = pose.x + s * cos(pose.theta);
      y = pose.y + s * sin(pose.theta);
    } else {
      x = pose.x + (sin(th) - sin(pose.theta)) / k;
      y = pose.y - (cos(th) - cos(pose.theta)) / k;
    }
    if (disc_blocked(map, x, y, radius)) return s - step;
  }
  return horizon;
}

/* Advances `nearest` and returns the carrot: the first pose at least `lookahead` away. */
static mrpb_pose2 carrot(mrpb_planner* p, mrpb_pose2 pose) {
  uint32_t i, best = p->nearest;
  double best_d = INFINITY;
  for (i = p->nearest; i < p->path_count && i < p->nearest + 200; ++i) {
    double d = hypot(p->path[i].x - pose.x, p->path[i].y - pose.y);
    if (d < best_d) best_d = d, best = i;
  }
  p->nearest = best;
  for (i = best; i < p->path_count; ++i)
    if (hypot(p->path[i].x - pose.x, p->path[i].y - pose.y) >= p->params.lookahead)
      return p->path[i];
  return p->path[p->path_count - 1];
}

/* The arc of curvature k from `pose`, `length` metres long. */
static void pp_keep_arc(pp_geometry* g, mrpb_pose2 pose, double k, double length) {
  uint32_t i;
  for (i = 0; i < PP_ARC_POINTS; ++i) {
    double s = length * i / (PP_ARC_POINTS - 1);
    double fx = fabs(k) < 1e-9 ? s : sin(k * s) / k;
    double fy = fabs(k) < 1e-9 ? 0.0 : (1.0 - cos(k * s)) / k;
    g->arc[i].x = pose.x + cos(pose.theta) * fx - sin(pose.theta) * fy;
    g->arc[i].y = pose.y + sin(pose.theta) * fx + cos(pose.theta) * fy;
  }
  g->arc_count = PP_ARC_POINTS;
}

static mrpb_status pp_plan(mrpb_planner* p, const mrpb_observation* obs, mrpb_command* cmd) {
  const double dt = p->robot.control_period;
  mrpb_pose2 pose = obs->pose, target;
  double dist_goal = hypot(obs->goal.x - pose.x, obs->goal.y - pose.y);
  double v = 0.0, w = 0.0, dx, dy, heading_err;
  p->geometry.has_carrot = 0;
  p->geometry.arc_count = 0;
  if (p->path_count == 0) {
    snprintf(p->error, sizeof p->error, "no global path yet");
    return MRPB_STATUS_NO_COMMAND;
  }
  if (dist_goal < p->params.goal_tolerance) {
    w = p->params.yaw_gain * wrap(obs->goal.theta - pose.theta);
  } else {
    target = carrot(p, pose);
    p->geometry.carrot.x = target.x;
    p->geometry.carrot.y = target.y;
    p->geometry.has_carrot = p->geometry.on;
    dx = cos(pose.theta) * (target.x - pose.x) + sin(pose.theta) * (target.y - pose.y);
    dy = -sin(pose.theta) * (target.x - pose.x) + cos(pose.theta) * (target.y - pose.y);
    heading_err = atan2(dy, dx);
    if (fabs(heading_err) > p->params.rotate_threshold) {
      w = heading_err > 0 ? p->robot.max_omega : -p->robot.max_omega;
    } else {
      double k = 2.0 * dy / (dx * dx + dy * dy);
      double free_len =
          free_arc_length(&obs->local_costmap, pose, k, p->robot.radius, p->params.slow_distance);
      if (p->geometry.on) pp_keep_arc(&p->geometry, pose, k, free_len);
      double scale = clampd((free_len - p->params.stop_distance) /
                                (p->params.slow_distance - p->params.stop_distance),
                            0.0, 1.0);
      v = fmin(p->params.max_speed, p->robot.max_vx) * scale;
      v = fmin(v, dist_goal); /* arrive gently */
      w = k * v;
    }
  }
  /* Respect the acceleration limits from the measured velocity. */
  v = clampd(v, obs->velocity.vx - p->robot.acc_vx * dt, obs->velocity.vx + p->robot.acc_vx * dt);
  w = clampd(w, obs->velocity.omega - p->robot.acc_omega * dt,
             obs->velocity.omega + p->robot.acc_omega * dt);
  cmd->velocity.vx = clampd(v, 0.0, p->robot.max_vx);
  cmd->velocity.vy = 0.0;
  cmd->velocity.omega = clampd(w, -p->robot.max_omega, p->robot.max_omega);
  return MRPB_STATUS_OK;
}

static const char* pp_last_error(mrpb_planner* p) { return p->error; }

static void pp_enable_geometry(mrpb_planner* p, int32_t on) {
  p->geometry.on = on;
  p->geometry.has_carrot = 0;
  p->geometry.arc_count = 0;
}

static mrpb_geometry_item pp_item(const char* name, mrpb_geometry_kind kind,
                                  mrpb_geometry_style style, const mrpb_point2* points,
                                  uint32_t count) {
  mrpb_geometry_item item;
  memset(&item, 0, sizeof item);
  item.struct_size = (uint32_t)sizeof item;
  item.name = name;
  item.kind = kind;
  item.style = style;
  item.point_count = count;
  item.points = points;
  return item;
}

static const mrpb_debug_geometry* pp_geometry_of(mrpb_planner* p) {
  pp_geometry* g = &p->geometry;
  uint32_t n = 0;
  if (!g->on) return NULL;
  if (g->has_carrot)
    g->items[n++] = pp_item("lookahead", MRPB_GEOMETRY_POINTS, MRPB_STYLE_TARGET, &g->carrot, 1);
  if (g->arc_count > 0)
    g->items[n++] =
        pp_item("arc", MRPB_GEOMETRY_POLYLINES, MRPB_STYLE_CHOSEN, g->arc, g->arc_count);
  g->view.struct_size = (uint32_t)sizeof g->view;
  g->view.item_count = n;
  g->view.items = g->items;
  return &g->view;
}

static const mrpb_debug_geometry_extension kGeometryExtension = {
    .struct_size = sizeof(mrpb_debug_geometry_extension),
    .enable = pp_enable_geometry,
    .geometry = pp_geometry_of};

static const void* pp_get_extension(mrpb_planner* p, const char* id) {
  (void)p;
  if (strcmp(id, MRPB_EXT_DEBUG_GEOMETRY) == 0) return &kGeometryExtension;
  return NULL;
}

/* It reads the costmap along its arc and follows the global path; scan and moving obstacles it
 * ignores, and it has no randomness. */
static const char* const kFeatures[] = {MRPB_FEATURE_USES_COSTMAP, MRPB_FEATURE_USES_GLOBAL_PATH,
                                        NULL};

static const mrpb_planner_descriptor kDescriptor = {
    .struct_size = sizeof(mrpb_planner_descriptor),
    .abi_major = MRPB_PLANNER_ABI_MAJOR,
    .abi_minor = MRPB_PLANNER_ABI_MINOR,
    .id = "pure_pursuit_c",
    .name = "Pure pursuit (C example)",
    .version = "1.0.0",
    .summary =
        "Pure pursuit on the global path that slows and stops for costmap obstacles; plain C.",
    .param_count = (uint32_t)PP_PARAM_COUNT,
    .params = kParams,
    .create = pp_create,
    .destroy = pp_destroy,
    .set_param = pp_set_param,
    .reset = pp_reset,
    .set_global_path = pp_set_global_path,
    .plan = pp_plan,
    .last_error = pp_last_error,
    .get_extension = pp_get_extension,
    .features = kFeatures,
};

MRPB_PLUGIN_EXPORT const mrpb_planner_descriptor* MRPB_PLANNER_ENTRY(uint32_t index) {
  return index == 0 ? &kDescriptor : NULL;
}
