// CableParams: the tunables of the z-based cable detector, with the thesis'
// defaults (section 3.2 and its Cloud::LineDetect) and Nadir's refinements.
#pragma once

namespace nadir {

struct CableParams {
  // --- Thesis defaults -----------------------------------------------------
  // Height image: h = (mean z - z) * height_scale, clamped from below at
  // height_clamp, so near things (cables) are high and deep trenches cannot
  // dominate. Units: height units per metre of z, and height units.
  double height_scale = 30;
  double height_clamp = -10;
  // Sobel |G_col| + |G_row| on h above this marks an edge pixel (height
  // units). With the 30x scale a straight step in z must exceed 0.5 m when it
  // runs along a pixel axis (response 4*dh) and 0.33 m at 45 deg (6*dh): the
  // detector only sees cables at least ~0.5 m above what lies under them.
  double sobel_threshold = 60;
  // Thesis accumulator: normal angles over [0, 360 deg) in theta_bins (4 deg
  // each) and rho over [0, image diagonal] in rho_bins (diagonal/300 px each,
  // 2.67 px at 640x480). The vote and separation thresholds below are in
  // these units.
  int theta_bins = 90;
  int rho_bins = 300;
  int min_votes = 130;                         // a line needs more votes than this
  double primary_ratio = 5.0 / 6.0;            // ... and more than this * best votes,
  double secondary_ratio = 4.0 / 7.0;          // or more than this * best votes
  int secondary_min_rho_separation_bins = 50;  // ... with rho this far off (bins)

  // --- Refinements -----------------------------------------------------------
  // Coarse bins: with 4 deg bins a line between two bin centres spreads its
  // votes over many rho bins and gets ~3x fewer than an aligned one. Nadir
  // votes at theta_subdivisions finer angles per thesis bin (0.5 deg) into
  // rho bins rho_subdivisions times finer (1.33 px), and scores a line by the
  // votes in a sliding window one thesis rho bin wide. Every line is then
  // scored as the thesis scores a line that falls exactly on its bins, so
  // min_votes keeps its value (rescaled x1: votes are still edge pixels in a
  // 2.67 px band along the line), and the rho separation is applied as
  // 50 thesis bins = 50 * rho_subdivisions fine bins = 133 px at 640x480.
  int theta_subdivisions = 8;
  int rho_subdivisions = 2;
  // "Clearly different" from the primary: rho more than the separation above
  // off, or orientation (mod 180) more than this off. The secondary must be
  // clearly different, and a clearly different line may take the 4/7 path.
  // The thesis asked rho alone for the 4/7 path (to keep the primary's
  // artefacts in neighbouring coarse cells out) and 20 of its bins (80 deg)
  // of normal angle for the secondary; in the fine accumulator a cable's own
  // artefacts stay within ~3 deg, and rho alone lost crossings whose lines
  // pass at similar distances from pixel (0, 0) (thesis' Cross_90_2: 180 and
  // 85 deg cables, rho 240 and 297 px).
  double secondary_min_orientation_separation_deg = 10;
  // A cable is a thin raised ridge: two parallel edges, rising towards each
  // other, at most max_cable_width_m apart. A single step (platform edge,
  // trench wall, building edge) has no such partner and is not reported as a
  // cable (the terrain graph reports it as a drop-off), nor does it set the
  // "best line" the ratios are taken against: that is the best cable-shaped
  // line. false = thesis behaviour (every strong straight edge is a cable).
  bool require_paired_edges = true;
  double max_cable_width_m = 0.06;  // widest cable (or cable bundle) expected
  double min_pair_fraction = 0.3;   // partner edge votes / the line's own votes
  int max_candidate_lines = 32;     // peaks checked for shape, strongest first

  // --- Cables near the baseline (issue 11, README "Cable response curve") --
  // A cable's ground-side edge is often no edge at all: the strip of ground
  // beside it that the right camera cannot see (occluded by the cable) is a
  // hole, f*B*(1/z_cable - 1/z_ground) px long along the rows, so
  // perpendicular to a cable at angle a from the baseline about that times
  // sin(a) wide (6 px at 10 deg for a cable 0.9 m up at 2.5 m). A Sobel window
  // touching it is no edge, so the ridge check finds no partner edge and
  // rejects the cable (measured: pair fraction 0 below ~25 deg). Such a hole
  // is ground, and it lies left of the cable in the (left, reference) image:
  // a run of holes along an image row, at most max_occlusion_fill_px long,
  // whose left bound is a point at least as far as its right bound, takes
  // the left bound's z (the background, as occlusion filling in stereo
  // does). It invents no step (it moves the step its two bounds already have
  // to the hole's right end, where the nearer thing begins), makes no edge
  // in a hole on ground of one height, and never raises a hole; holes with
  // the nearer point on their left are no occlusion and stay holes. 0 = no filling (holes are never
  // edges: the behaviour up to issue 11). It must cover the widest occlusion of the matcher's depth
  // range: a cable at the mission's nearest 0.8 m over ground at 3.2 m hides
  // f*B*(1/0.8 - 1/3.2) = 155 px of a row (measured: 48 px lost every cable
  // 1.2 m up below 12.5 deg, whose occlusion is 61 px; 100 and 160 found
  // them all). Longer only fills wider blobs of unmatched ground, which
  // take the ground's own z.
  double max_occlusion_fill_px = 160;
  // Up to max_cables cables per view. The first (the strongest ridge) is the
  // primary; every further one needs more than further_cable_ratio x its
  // votes, a ridge shape, and at most max_shared_support of the edge pixels
  // voting for it may lie on a reported cable's ridge (more: it is a line
  // through that cable's own pixels, e.g. a sagging cable near the baseline
  // seen as a second line 4 deg off, measured in the thesis experiment; a
  // crossing cable shares only the pixels near the crossing). The thesis' 5/6 and 4/7 ratios
  // dropped real cables whose image is short (a cable crossing a corner of the view has a fraction
  // of the votes of one across its middle); min_votes and the ridge check are what keep edges that
  // are not cables out. Lower ratio: weaker cables kept, but a cable's artefact lines too.
  // thesis_vote_rule = true restores the thesis' rule (primary + at most one secondary,
  // primary_ratio / secondary_ratio / secondary_min_rho_separation_bins above).
  bool thesis_vote_rule = false;
  int max_cables = 4;
  double further_cable_ratio = 0.25;
  double max_shared_support = 0.5;
};

}  // namespace nadir
