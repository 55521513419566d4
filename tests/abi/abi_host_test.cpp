// planner.hpp's mrpb::Host over a host of the test's own: each extension is found by id, used
// through the host pointer, and ignored when the host lacks it or offers it below its 1.0 size.
#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

#include "mrpb/planner.hpp"

namespace {

struct FakeHost {
  mrpb_host host{sizeof(mrpb_host), this, &FakeHost::extension};
  std::vector<std::string> lines;
  mrpb_episode_info episode{sizeof(mrpb_episode_info), 77, "key", "office02", "t1"};
  uint32_t clock_size = sizeof(mrpb_host_clock);  // what it claims for its clock extension

  static FakeHost& of(const mrpb_host* h) { return *static_cast<FakeHost*>(h->host_data); }
  static void log(const mrpb_host* h, mrpb_log_level level, const char* message) {
    of(h).lines.push_back(std::to_string(level) + " " + message);
  }
  static const mrpb_episode_info* current(const mrpb_host* h) { return &of(h).episode; }
  static double now(const mrpb_host*) { return 12.5; }
  static const void* extension(const mrpb_host* h, const char* id) {
    static const mrpb_host_log log_ext{sizeof(mrpb_host_log), &FakeHost::log};
    static const mrpb_host_episode episode_ext{sizeof(mrpb_host_episode), &FakeHost::current};
    static mrpb_host_clock clock_ext{sizeof(mrpb_host_clock), &FakeHost::now};
    clock_ext.struct_size = of(h).clock_size;
    if (std::strcmp(id, MRPB_HOST_EXT_LOG) == 0) return &log_ext;
    if (std::strcmp(id, MRPB_HOST_EXT_EPISODE) == 0) return &episode_ext;
    if (std::strcmp(id, MRPB_HOST_EXT_CLOCK) == 0) return &clock_ext;
    return nullptr;
  }
};

TEST(AbiHost, UsesEveryExtensionTheHostOffers) {
  FakeHost fake;
  const mrpb::Host host(&fake.host);
  host.log(MRPB_LOG_WARNING, "hello");
  EXPECT_EQ(fake.lines, std::vector<std::string>{"2 hello"});
  ASSERT_NE(host.episode(), nullptr);
  EXPECT_EQ(host.episode()->seed, 77u);
  EXPECT_STREQ(host.episode()->scenario, "office02");
  EXPECT_EQ(host.now(), 12.5);
}

TEST(AbiHost, AnExtensionBelowItsSizeOrAMissingHostOffersNothing) {
  FakeHost fake;
  fake.clock_size = sizeof(uint32_t);  // a struct_size that cannot hold now()
  EXPECT_FALSE(mrpb::Host(&fake.host).now().has_value());
  const mrpb::Host none(nullptr);
  none.log(MRPB_LOG_ERROR, "dropped");
  EXPECT_EQ(none.episode(), nullptr);
  EXPECT_FALSE(none.now().has_value());
}

}  // namespace
