// The site choice's buffers, kept by whoever chooses site after site (the
// analysis workspace) so that a warm choice does not allocate them again.
#pragma once

#include "engine/terrain/ground_lattice.h"
#include "engine/terrain/lattice_disc.h"

namespace nadir {

struct SiteScratch {
  GroundLattice lattice;  // the cloud's ground points, built once a choice
  DiscStepScratch step;
};

}  // namespace nadir
