// `mrpb view`'s page: one self-contained HTML file (no server, no network) that replays an
// episode's frames on its map (docs/viewer.md).
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>

#include "mrpb/episode_frames.hpp"

namespace mrpb {

// What the page keeps of each call's geometry, for size: candidate items (DWA's samples,
// MPPI's rollouts) at most kViewerCandidateParts polylines of kViewerPartPoints points each,
// other items kViewerOtherParts of kViewerOtherPartPoints (points items: 8 x as many points).
inline constexpr std::size_t kViewerCandidateParts = 60;
inline constexpr std::size_t kViewerPartPoints = 8;
inline constexpr std::size_t kViewerOtherParts = 400;
inline constexpr std::size_t kViewerOtherPartPoints = 200;

EpisodeFrames thinnedForViewer(EpisodeFrames frames);

// The page's text.
std::string viewerPage(const EpisodeFrames& frames);
// Writes the page to `file` atomically (throws mrpb::Error naming it).
void writeViewer(const std::filesystem::path& file, const EpisodeFrames& frames);

}  // namespace mrpb
