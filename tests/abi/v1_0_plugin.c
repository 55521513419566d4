/*
 * A planner compiled against the frozen ABI 1.0 header (tests/abi/v1_0/mrpb/planner.h) and
 * nothing else, as an outside author's binary would be: the test loads it into the current host
 * and runs a real episode, so a host that no longer honours ABI 1.0 fails. It uses every part
 * of the 1.0 contract a plugin meets: a parameter, the host's log and episode extensions, the
 * stats extension and the features list.
 *
 * It steers toward the first pose of the global path at least `lookahead` away, turns in place
 * when that pose is far off its heading, and turns to the goal's yaw once within 0.1 m of it.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "mrpb/planner.h"

#if MRPB_PLANNER_ABI_MAJOR != 1 || MRPB_PLANNER_ABI_MINOR != 0
#error "this plugin must be compiled against the frozen ABI 1.0 header"
#endif

static const double kTwoPi = 6.283185307179586;

enum { STAT_CALLS, STAT_SEED, STAT_COUNT };
static const char* const kStatNames[STAT_COUNT] = {"calls", "episode_seed"};

struct mrpb_planner {
  mrpb_robot robot;
  const mrpb_host* host;
  const mrpb_host_log* log;
  const mrpb_host_episode* episode;
  double lookahead;
  double stats[STAT_COUNT];
};

static const mrpb_param_info kParams[] = {
    {.struct_size = sizeof(mrpb_param_info),
     .key = "lookahead",
     .kind = MRPB_PARAM_DOUBLE,
     .default_value = 0.5,
     .min_value = 0.1,
     .max_value = 3.0,
     .unit = "m",
     .help = "Distance to the point on the path it steers to."}};

static const void* host_extension(const mrpb_host* h, const char* id, uint32_t size) {
  const uint32_t* ext = (const uint32_t*)h->get_extension(h, id);
  return ext != NULL && *ext >= size ? ext : NULL;
}

static mrpb_planner* v1_create(const mrpb_planner_descriptor* d, const mrpb_robot* r,
                               const mrpb_host* h) {
  mrpb_planner* p = (mrpb_planner*)calloc(1, sizeof(mrpb_planner));
  (void)d;
  if (p == NULL) return NULL;
  p->robot = *r;
  p->lookahead = kParams[0].default_value;
  p->host = h;
  p->log = (const mrpb_host_log*)host_extension(h, MRPB_HOST_EXT_LOG, sizeof(mrpb_host_log));
  p->episode =
      (const mrpb_host_episode*)host_extension(h, MRPB_HOST_EXT_EPISODE, sizeof(mrpb_host_episode));
  return p;
}

static void v1_destroy(mrpb_planner* p) { free(p); }

static mrpb_status v1_set_param(mrpb_planner* p, const char* key, const mrpb_param_value* v) {
  if (strcmp(key, "lookahead") != 0) return MRPB_STATUS_UNKNOWN_PARAM;
  p->lookahead = v->real;
  return MRPB_STATUS_OK;
}

static mrpb_status v1_reset(mrpb_planner* p, uint64_t seed) {
  p->stats[STAT_CALLS] = 0.0;
  p->stats[STAT_SEED] = p->episode != NULL ? (double)p->episode->current(p->host)->seed : -1.0;
  if (p->log != NULL && (double)seed != p->stats[STAT_SEED])
    p->log->log(p->host, MRPB_LOG_ERROR, "the episode extension disagrees with reset()'s seed");
  return MRPB_STATUS_OK;
}

static mrpb_status v1_set_global_path(mrpb_planner* p, const mrpb_path_view* path) {
  (void)p, (void)path; /* the pruned path comes with every observation */
  return MRPB_STATUS_OK;
}

static double clamp(double v, double lo, double hi) { return v < lo ? lo : (v > hi ? hi : v); }

static mrpb_pose2 carrot(const mrpb_planner* p, const mrpb_observation* o) {
  uint32_t i;
  for (i = 0; i < o->global_path.count; ++i) {
    const mrpb_pose2 q = o->global_path.poses[i];
    if (hypot(q.x - o->pose.x, q.y - o->pose.y) >= p->lookahead) return q;
  }
  return o->goal;
}

static mrpb_status v1_plan(mrpb_planner* p, const mrpb_observation* o, mrpb_command* cmd) {
  const double dt = p->robot.control_period;
  double v = 0.0, w, heading;
  p->stats[STAT_CALLS] += 1.0;
  if (hypot(o->goal.x - o->pose.x, o->goal.y - o->pose.y) < 0.1) {
    w = remainder(o->goal.theta - o->pose.theta, kTwoPi) / dt;
  } else {
    const mrpb_pose2 c = carrot(p, o);
    heading = remainder(atan2(c.y - o->pose.y, c.x - o->pose.x) - o->pose.theta, kTwoPi);
    w = heading / (4.0 * dt);
    if (fabs(heading) < 0.8) v = 0.3;
  }
  v = clamp(v, o->velocity.vx - p->robot.acc_vx * dt, o->velocity.vx + p->robot.acc_vx * dt);
  w = clamp(w, o->velocity.omega - p->robot.acc_omega * dt,
            o->velocity.omega + p->robot.acc_omega * dt);
  cmd->velocity.vx = clamp(v, 0.0, p->robot.max_vx);
  cmd->velocity.omega = clamp(w, -p->robot.max_omega, p->robot.max_omega);
  return MRPB_STATUS_OK;
}

static const char* v1_last_error(mrpb_planner* p) {
  (void)p;
  return "";
}

static uint32_t v1_stat_count(mrpb_planner* p) {
  (void)p;
  return STAT_COUNT;
}

static void v1_stat(mrpb_planner* p, uint32_t i, const char** name, double* value) {
  *name = i < STAT_COUNT ? kStatNames[i] : "";
  *value = i < STAT_COUNT ? p->stats[i] : 0.0;
}

static const mrpb_stats_extension kStats = {
    .struct_size = sizeof(mrpb_stats_extension), .count = v1_stat_count, .get = v1_stat};

static const void* v1_get_extension(mrpb_planner* p, const char* id) {
  (void)p;
  return strcmp(id, MRPB_EXT_STATS) == 0 ? &kStats : NULL;
}

static const char* const kFeatures[] = {MRPB_FEATURE_USES_GLOBAL_PATH, NULL};

static const mrpb_planner_descriptor kDescriptor = {
    .struct_size = sizeof(mrpb_planner_descriptor),
    .abi_major = MRPB_PLANNER_ABI_MAJOR,
    .abi_minor = MRPB_PLANNER_ABI_MINOR,
    .id = "abi_v1_0",
    .name = "ABI 1.0 carrot follower (test)",
    .version = "1.0.0",
    .summary = "Follows the global path; compiled against the frozen ABI 1.0 header.",
    .param_count = 1,
    .params = kParams,
    .create = v1_create,
    .destroy = v1_destroy,
    .set_param = v1_set_param,
    .reset = v1_reset,
    .set_global_path = v1_set_global_path,
    .plan = v1_plan,
    .last_error = v1_last_error,
    .get_extension = v1_get_extension,
    .features = kFeatures,
};

MRPB_PLUGIN_EXPORT const mrpb_planner_descriptor* MRPB_PLANNER_ENTRY(uint32_t index) {
  return index == 0 ? &kDescriptor : NULL;
}
