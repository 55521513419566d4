/*
 * The parts of planner.h's contract that the test plugins keep trivial: no parameters, a reset
 * that restarts the call count, a global path that is ignored. Include after defining
 * struct mrpb_planner with an int `calls`.
 */
#ifndef MRPB_TEST_PLANNER_STUBS_H
#define MRPB_TEST_PLANNER_STUBS_H

#include "mrpb/planner.h"

static mrpb_status t_set_param(mrpb_planner* p, const char* k, const mrpb_param_value* v) {
  (void)p, (void)k, (void)v;
  return MRPB_STATUS_UNKNOWN_PARAM;
}
static mrpb_status t_reset(mrpb_planner* p, uint64_t seed) {
  (void)seed;
  p->calls = 0;
  return MRPB_STATUS_OK;
}
static mrpb_status t_set_global_path(mrpb_planner* p, const mrpb_path_view* path) {
  (void)p, (void)path;
  return MRPB_STATUS_OK;
}

/* The descriptor of a test plugin: its id from MRPB_TEST_PLANNER_ID, the functions named t_*. */
#define MRPB_TEST_DESCRIPTOR(name_, version_, summary_)                                   \
  {                                                                                       \
    .struct_size = sizeof(mrpb_planner_descriptor), .abi_major = MRPB_PLANNER_ABI_MAJOR,  \
    .abi_minor = MRPB_PLANNER_ABI_MINOR, .id = MRPB_TEST_PLANNER_ID, .name = name_,       \
    .version = version_, .summary = summary_, .param_count = 0, .params = NULL,           \
    .create = t_create, .destroy = t_destroy, .set_param = t_set_param, .reset = t_reset, \
    .set_global_path = t_set_global_path, .plan = t_plan, .last_error = t_last_error,     \
    .get_extension = t_get_extension                                                      \
  }

#endif
