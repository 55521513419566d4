/*
 * A test plugin that queries every host extension of planner.h and reports what it got, so that
 * a test can check the host's side from a plugin's point of view:
 *  - reset() reads MRPB_HOST_EXT_EPISODE (the host must update it before reset());
 *  - plan() writes one warning through MRPB_HOST_EXT_LOG naming the episode it was told about,
 *    reads MRPB_HOST_EXT_CLOCK, and asks for an id no host offers;
 *  - its statistics: the seed reset() saw, the clock and its step since the last plan(), and
 *    1/0 for each extension found and for the unknown id giving NULL.
 * It drives straight ahead at 0.3 m/s.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "mrpb/planner.h"

enum { SEED, CLOCK, CLOCK_STEP, HAS_LOG, HAS_EPISODE, HAS_CLOCK, UNKNOWN_IS_NULL, STAT_COUNT };
static const char* const kStatNames[STAT_COUNT] = {
    "seed", "clock", "clock_step", "has_log", "has_episode", "has_clock", "unknown_is_null"};

struct mrpb_planner {
  const mrpb_host* host; /* valid until destroy() */
  const mrpb_host_log* log;
  const mrpb_host_episode* episode;
  const mrpb_host_clock* clock;
  double stats[STAT_COUNT];
};

static const void* host_extension(const mrpb_planner* p, const char* id, uint32_t size) {
  const uint32_t* ext = (const uint32_t*)p->host->get_extension(p->host, id);
  return ext != NULL && *ext >= size ? ext : NULL;
}

static mrpb_planner* probe_create(const mrpb_planner_descriptor* d, const mrpb_robot* r,
                                  const mrpb_host* h) {
  mrpb_planner* p = (mrpb_planner*)calloc(1, sizeof(mrpb_planner));
  (void)d, (void)r;
  if (p == NULL || h == NULL || h->struct_size < sizeof(mrpb_host)) return p;
  p->host = h;
  p->log = (const mrpb_host_log*)host_extension(p, MRPB_HOST_EXT_LOG, sizeof(mrpb_host_log));
  p->episode =
      (const mrpb_host_episode*)host_extension(p, MRPB_HOST_EXT_EPISODE, sizeof(mrpb_host_episode));
  p->clock =
      (const mrpb_host_clock*)host_extension(p, MRPB_HOST_EXT_CLOCK, sizeof(mrpb_host_clock));
  p->stats[HAS_LOG] = p->log != NULL;
  p->stats[HAS_EPISODE] = p->episode != NULL;
  p->stats[HAS_CLOCK] = p->clock != NULL;
  return p;
}

static void probe_destroy(mrpb_planner* p) { free(p); }

static mrpb_status probe_set_param(mrpb_planner* p, const char* k, const mrpb_param_value* v) {
  (void)p, (void)k, (void)v;
  return MRPB_STATUS_UNKNOWN_PARAM;
}

static mrpb_status probe_reset(mrpb_planner* p, uint64_t seed) {
  (void)seed; /* what the host extension says is under test, not the argument */
  if (p->episode != NULL) p->stats[SEED] = (double)p->episode->current(p->host)->seed;
  p->stats[CLOCK] = 0.0;
  return MRPB_STATUS_OK;
}

static mrpb_status probe_set_global_path(mrpb_planner* p, const mrpb_path_view* path) {
  (void)p, (void)path;
  return MRPB_STATUS_OK;
}

static void log_episode(const mrpb_planner* p) {
  const mrpb_episode_info* e = p->episode != NULL ? p->episode->current(p->host) : NULL;
  char line[512];
  if (p->log == NULL || e == NULL) return;
  snprintf(line, sizeof line, "probe: scenario=%s test=%s seed=%llu key=%s", e->scenario, e->test,
           (unsigned long long)e->seed, e->key);
  p->log->log(p->host, MRPB_LOG_WARNING, line);
}

static mrpb_status probe_plan(mrpb_planner* p, const mrpb_observation* obs, mrpb_command* cmd) {
  (void)obs;
  log_episode(p);
  if (p->clock != NULL) {
    const double now = p->clock->now(p->host);
    p->stats[CLOCK_STEP] = p->stats[CLOCK] > 0.0 ? now - p->stats[CLOCK] : 0.0;
    p->stats[CLOCK] = now;
  }
  p->stats[UNKNOWN_IS_NULL] = p->host->get_extension(p->host, "mrpb.host.no_such.v1") == NULL;
  cmd->velocity.vx = 0.3;
  return MRPB_STATUS_OK;
}

static const char* probe_last_error(mrpb_planner* p) {
  (void)p;
  return "";
}

static uint32_t probe_stat_count(mrpb_planner* p) {
  (void)p;
  return STAT_COUNT;
}

static void probe_stat(mrpb_planner* p, uint32_t i, const char** name, double* value) {
  *name = i < STAT_COUNT ? kStatNames[i] : "";
  *value = i < STAT_COUNT ? p->stats[i] : 0.0;
}

static const mrpb_stats_extension kStats = {
    .struct_size = sizeof(mrpb_stats_extension), .count = probe_stat_count, .get = probe_stat};

static const void* probe_get_extension(mrpb_planner* p, const char* id) {
  (void)p;
  return strcmp(id, MRPB_EXT_STATS) == 0 ? &kStats : NULL;
}

static const mrpb_planner_descriptor kDescriptor = {
    .struct_size = sizeof(mrpb_planner_descriptor),
    .abi_major = MRPB_PLANNER_ABI_MAJOR,
    .abi_minor = MRPB_PLANNER_ABI_MINOR,
    .id = "host_probe",
    .name = "Host extension probe",
    .version = "1.0.0",
    .summary = "Queries every host extension and reports what it got, for tests.",
    .create = probe_create,
    .destroy = probe_destroy,
    .set_param = probe_set_param,
    .reset = probe_reset,
    .set_global_path = probe_set_global_path,
    .plan = probe_plan,
    .last_error = probe_last_error,
    .get_extension = probe_get_extension,
};

MRPB_PLUGIN_EXPORT const mrpb_planner_descriptor* MRPB_PLANNER_ENTRY(uint32_t index) {
  return index == 0 ? &kDescriptor : NULL;
}
