#pragma once
// Basic types of the crawl representation (thesis section 2.5.3: the state is
// (x, y, theta) of the centre of mass of the crawling robot).
//
// A CrawlPose names the COM frame of the crawling posture in the world: its
// origin is the projection of the centre of mass onto the support surface
// (z = the surface's height), its x axis the crawling direction (yaw), z up.
// The posture (posture.h) is stored in that frame.

#include "mrmha/world/surface_pose.h"

namespace mrmha::crawl {

/// The COM frame of the crawling posture (see above); a world::SurfacePose of its own type.
struct CrawlPose : world::SurfacePose {};

using world::wrap_angle;

}  // namespace mrmha::crawl
