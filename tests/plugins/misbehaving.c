/*
 * Test plugins that break the contract in one way each, selected by MRPB_TEST_BEHAVIOUR:
 *   NO_ENTRY      exports no entry symbol (not a plugin)
 *   ABI_V2        exports only the entry of ABI major 2
 *   SMALL_STRUCT  declares a descriptor smaller than ABI 1.0's
 *   DUPLICATE_ID  reuses the id of the C example plugin
 *   CRASH         dereferences NULL in plan() on the third call
 *   HANG          loops forever in plan() on the third call
 *   NAN_COMMAND   returns a NaN velocity on the third call
 *   NO_COMMAND    finds no command from the third call on (what move_base's patience counts)
 *   BAD_ID        an id planner.h forbids ("Bad-Id")
 *   BAD_DEFAULT   a parameter whose default lies outside its own range
 *   BAD_FEATURE   a feature name planner.h forbids ("Uses_Scan")
 *   NULL_FN       a NULL plan function
 *   TWICE         offers the same id twice
 * Otherwise they drive straight ahead at 0.3 m/s, so an episode runs until the fault.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "mrpb/planner.h"

#define BEHAVIOUR_IS(name) (strcmp(MRPB_TEST_BEHAVIOUR, #name) == 0)

struct mrpb_planner {
  int calls;
};

#include "test_planner_stubs.h"

static mrpb_planner* t_create(const mrpb_planner_descriptor* d, const mrpb_robot* r,
                              const mrpb_host* h) {
  (void)d, (void)r, (void)h;
  return (mrpb_planner*)calloc(1, sizeof(mrpb_planner));
}
static void t_destroy(mrpb_planner* p) { free(p); }
static mrpb_status t_plan(mrpb_planner* p, const mrpb_observation* obs, mrpb_command* cmd) {
  volatile int* null_ptr = NULL;
  (void)obs;
  if (++p->calls >= 3) {
    if (BEHAVIOUR_IS(CRASH)) *null_ptr = 1;
    if (BEHAVIOUR_IS(HANG))
      for (;;) {
      }
    if (BEHAVIOUR_IS(NAN_COMMAND)) {
      cmd->velocity.vx = NAN;
      return MRPB_STATUS_OK;
    }
    if (BEHAVIOUR_IS(NO_COMMAND)) return MRPB_STATUS_NO_COMMAND;
  }
  cmd->velocity.vx = 0.3;
  return MRPB_STATUS_OK;
}
static const char* t_last_error(mrpb_planner* p) {
  (void)p;
  return "";
}
static const void* t_get_extension(mrpb_planner* p, const char* id) {
  (void)p, (void)id;
  return NULL;
}

static const mrpb_param_info kBadDefault[] = {
    {sizeof(mrpb_param_info), "speed", MRPB_PARAM_DOUBLE, 2.0, 0.0, 1.0, "m/s", "", NULL, 0}};

static const char* const kBadFeatures[] = {"uses-costmap", "Uses_Scan", NULL};

static const mrpb_planner_descriptor kDescriptor =
    MRPB_TEST_DESCRIPTOR("test planner", "0.0.1", "Misbehaves on purpose, for tests.");

static const mrpb_planner_descriptor* entry(uint32_t index) {
  static mrpb_planner_descriptor changed;
  if (index > (BEHAVIOUR_IS(TWICE) ? 1u : 0u)) return NULL;
  changed = kDescriptor;
  if (BEHAVIOUR_IS(SMALL_STRUCT)) changed.struct_size = 16;
  if (BEHAVIOUR_IS(BAD_ID)) changed.id = "Bad-Id";
  if (BEHAVIOUR_IS(BAD_DEFAULT)) changed.param_count = 1, changed.params = kBadDefault;
  if (BEHAVIOUR_IS(NULL_FN)) changed.plan = NULL;
  if (BEHAVIOUR_IS(BAD_FEATURE)) changed.features = kBadFeatures;
  return &changed;
}

#if defined(MRPB_TEST_ENTRY_V2)
MRPB_PLUGIN_EXPORT const mrpb_planner_descriptor* mrpb_planner_entry_v2(uint32_t index) {
  return entry(index);
}
#elif !defined(MRPB_TEST_NO_ENTRY)
MRPB_PLUGIN_EXPORT const mrpb_planner_descriptor* MRPB_PLANNER_ENTRY(uint32_t index) {
  return entry(index);
}
#else
MRPB_PLUGIN_EXPORT int mrpb_not_a_planner(void) { return entry(0) != NULL; }
#endif
