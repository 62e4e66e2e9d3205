#pragma once
// The colours of a plan, per representation: the SVG of `mrmha plan` (plan_multi.cpp) and the 3D viewer
// (viewer_html.cpp) draw with the same ones (docs/plan.md, docs/viewer.md).

namespace mrmha::cli {

constexpr const char* kLeft = "#1f77b4";        // bipedal, left sole, executable
constexpr const char* kRight = "#2ca02c";       // bipedal, right sole, executable
constexpr const char* kTracking = "#ff7f0e";    // bipedal, not executable (stairs): tracking needed
constexpr const char* kLadder = "#9467bd";      // ladder contacts
constexpr const char* kCrawl = "#8c564b";       // crawl body box
constexpr const char* kTransition = "#e377c2";  // a transition between representations
constexpr const char* kRegion = "#bcbd22";      // full-dimensional regions (adaptive dimensionality)
constexpr const char* kExpanded = "#d62728";    // the expanded states
constexpr const char* kPath = "#7f7f7f";        // the line through the plan's states

}  // namespace mrmha::cli
