// SPDX-License-Identifier: BSD-3-Clause
// The region figures of the gallery (RegionFigures.cxx).
#ifndef RegionFigures_h
#define RegionFigures_h

#include <string>

/// Write regions-section.png and regions-sphere.png into `folder`.
void RenderRegionFigures(const std::string& folder);

#endif
