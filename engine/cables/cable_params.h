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
};

}  // namespace nadir
