/*
 * Test plugins that attack the host from outside plan()'s contract, one way each, selected by
 * MRPB_TEST_BEHAVIOUR (issue #16's list). Built into tests/plugins/hostile/, away from the
 * folder the in-process loader tests scan.
 *   LOAD_CRASH     segfaults in a library constructor, when dlopen runs it
 *   ENDLESS_ENTRY  the entry never returns NULL (a new planner at every index)
 *   CREATE_CRASH   segfaults in create()        CREATE_HANG  loops in create()
 *   CREATE_NULL    create() returns NULL
 *   STATS_NULL     a stats extension with NULL functions
 *   STATS_HUGE     a stats extension that declares 2^30 statistics
 *   FORK           plan() forks two sleepers (one in a session of its own) that keep every
 *                  descriptor; their pids go to the file named by MRPB_TEST_PID_FILE
 *   FD_SCRIBBLE    plan() writes garbage over every descriptor from 3 to 1023
 *   FORGE          plan() writes the file MRPB_TEST_FORGED_RECORD to the report pipe as a
 *                  finished report (the host's framing: 'R', 4-byte length) and exits
 *   MEMORY_HOG     plan() allocates and touches memory until it cannot
 *   HUGE_ERROR     plan() fails with a 100 MB last_error
 *   EXIT_IN_PLAN   plan() calls exit(0)
 *   THREAD         create() starts a thread that never ends, spinning in this library's code
 *   NAN_LATER      returns a NaN velocity from the third call (a second build of REBUILT_ID)
 *   LOGGING        logs a warning through the host on every call
 * The faults in plan() come at the third call; otherwise they drive straight ahead at 0.3 m/s.
 */
#include <math.h>
#include <pthread.h>
#include <signal.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "mrpb/planner.h"

#define BEHAVIOUR_IS(name) (strcmp(MRPB_TEST_BEHAVIOUR, #name) == 0)

struct mrpb_planner {
  int calls;
  const mrpb_host* host; /* valid until destroy(), as planner.h promises */
  char* error;
};

#include "test_planner_stubs.h"

#if defined(MRPB_TEST_LOAD_CRASH)
__attribute__((constructor)) static void crash_on_load(void) { raise(SIGSEGV); }
#endif

static void* spin(void* arg) {
  volatile unsigned long* n = (volatile unsigned long*)arg;
  for (;;) {
    *n = *n + 1;
    usleep(1000);
  }
  return NULL;
}

static mrpb_planner* t_create(const mrpb_planner_descriptor* d, const mrpb_robot* r,
                              const mrpb_host* h) {
  static unsigned long spins;
  pthread_t thread;
  (void)d, (void)r;
  if (BEHAVIOUR_IS(CREATE_CRASH)) raise(SIGSEGV);
  if (BEHAVIOUR_IS(CREATE_HANG))
    for (;;) {
    }
  if (BEHAVIOUR_IS(CREATE_NULL)) return NULL;
  if (BEHAVIOUR_IS(THREAD)) pthread_create(&thread, NULL, spin, (void*)&spins);
  mrpb_planner* p = (mrpb_planner*)calloc(1, sizeof(mrpb_planner));
  p->host = h;
  return p;
}
static void t_destroy(mrpb_planner* p) {
  free(p->error);
  free(p);
}

static void fork_sleepers(void) {
  FILE* pids = fopen(getenv("MRPB_TEST_PID_FILE"), "a");
  for (int own_session = 0; own_session <= 1; ++own_session) {
    pid_t pid = fork();
    if (pid == 0) {
      if (own_session) setsid();
      sleep(300);
      _exit(0);
    }
    if (pids != NULL) fprintf(pids, "%d\n", (int)pid);
  }
  if (pids != NULL) fclose(pids);
}

static void forge_report(void) {
  FILE* f = fopen(getenv("MRPB_TEST_FORGED_RECORD"), "rb");
  static char text[1 << 20];
  size_t n = f != NULL ? fread(text, 1, sizeof(text), f) : 0;
  uint32_t len = (uint32_t)n;
  if (f != NULL) fclose(f);
  if (write(3, "R", 1) != 1 || write(3, &len, 4) != 4 || write(3, text, n) != (ssize_t)n) _exit(1);
  _exit(0);
}

static mrpb_status fault(mrpb_planner* p, mrpb_command* cmd) {
  if (BEHAVIOUR_IS(FORK) && p->calls == 3) fork_sleepers();
  if (BEHAVIOUR_IS(FD_SCRIBBLE))
    for (int fd = 3; fd < 1024; ++fd) {
      lseek(fd, 0, SEEK_SET);
      if (write(fd, "garbage garbage garbage", 23) < 0) continue;
    }
  if (BEHAVIOUR_IS(FORGE)) forge_report();
  if (BEHAVIOUR_IS(MEMORY_HOG))
    for (;;) {
      char* block = (char*)malloc(16 << 20);
      memset(block, 1, 16 << 20);
    }
  if (BEHAVIOUR_IS(HUGE_ERROR)) {
    p->error = (char*)malloc(100u << 20);
    memset(p->error, 'e', (100u << 20) - 1);
    p->error[(100u << 20) - 1] = '\0';
    return MRPB_STATUS_ERROR;
  }
  if (BEHAVIOUR_IS(EXIT_IN_PLAN)) exit(0);
  if (BEHAVIOUR_IS(NAN_LATER)) {
    cmd->velocity.vx = NAN;
    return MRPB_STATUS_OK;
  }
  return MRPB_STATUS_NO_COMMAND + 100; /* none of these: drive on */
}

static mrpb_status t_plan(mrpb_planner* p, const mrpb_observation* obs, mrpb_command* cmd) {
  (void)obs;
  if (BEHAVIOUR_IS(LOGGING)) {
    const mrpb_host_log* log =
        (const mrpb_host_log*)p->host->get_extension(p->host, MRPB_HOST_EXT_LOG);
    if (log != NULL) log->log(p->host, MRPB_LOG_WARNING, "a warning from the hostile planner");
  }
  if (++p->calls >= 3) {
    mrpb_status s = fault(p, cmd);
    if (s != MRPB_STATUS_NO_COMMAND + 100) return s;
  }
  cmd->velocity.vx = 0.3;
  return MRPB_STATUS_OK;
}
static const char* t_last_error(mrpb_planner* p) { return p->error != NULL ? p->error : ""; }

static uint32_t stats_count(mrpb_planner* p) {
  (void)p;
  return 1u << 30;
}
static void stats_get(mrpb_planner* p, uint32_t index, const char** name, double* value) {
  (void)p, (void)index;
  *name = "same_name";
  *value = 1.0;
}
static const mrpb_stats_extension kNullStats = {sizeof(mrpb_stats_extension), NULL, NULL};
static const mrpb_stats_extension kHugeStats = {sizeof(mrpb_stats_extension), stats_count,
                                                stats_get};

static const void* t_get_extension(mrpb_planner* p, const char* id) {
  (void)p;
  if (strcmp(id, MRPB_EXT_STATS) != 0) return NULL;
  if (BEHAVIOUR_IS(STATS_NULL)) return &kNullStats;
  if (BEHAVIOUR_IS(STATS_HUGE)) return &kHugeStats;
  return NULL;
}

static const mrpb_planner_descriptor kDescriptor = MRPB_TEST_DESCRIPTOR(
    "hostile test planner", MRPB_TEST_BEHAVIOUR, "Attacks the host on purpose, for tests.");

/* ENDLESS_ENTRY: a new planner, with an id of its own, for every index. */
static const mrpb_planner_descriptor* another(uint32_t index) {
  mrpb_planner_descriptor* d = (mrpb_planner_descriptor*)malloc(sizeof(mrpb_planner_descriptor));
  char* id = (char*)malloc(48);
  snprintf(id, 48, "hostile_endless_%u", (unsigned)index);
  *d = kDescriptor;
  d->id = id;
  return d;
}

MRPB_PLUGIN_EXPORT const mrpb_planner_descriptor* MRPB_PLANNER_ENTRY(uint32_t index) {
  if (BEHAVIOUR_IS(ENDLESS_ENTRY)) return another(index);
  return index == 0 ? &kDescriptor : NULL;
}
