#pragma once
// Where a wave overturns, from the fluid particles of one snapshot, and the plunge point
// and jet touchdown of each wave from a time series of snapshots (the SF05 plunge point,
// x_p = 4.95 +- 0.02 m in Stansby & Feng 2005, is measured the same way: where the crest's
// front face first turns past vertical).
//
// One snapshot (detect_overturn), for waves travelling towards +x:
//  1. Occupancy: the fluid particles inside the window [x0, x1] x [z0, z1] are binned onto
//     square cells of side `cell` (about 1.5 dx: every cell of a lattice of spacing dx holds
//     a particle, so still water has no empty cells). Column i spans
//     [x0 + i cell, x0 + (i + 1) cell), the last one reaching up to a cell past x1 (so is
//     the top row past z1: whole cells, none cut short); positions below are cell centres.
//  2. Main body: the occupied cells 8-connected to a seed, the seeds being the lowest
//     occupied cell of each column if its centre lies below `seed_level` (the still-water
//     level): the water standing on the bed. Spray and droplets that have come off the
//     surface are not connected to it and do not count.
//  3. Ground: in each column, the cells below its lowest main-body cell (the bed and what
//     lies under it); neither air nor water. Air: every other cell not in the main body
//     (spray cells included, so a droplet under a jet does not close the gap).
//  4. Exterior air: the air cells 4-connected to the window's top row.
//  5. Overhung column: one holding a run of at least `min_gap` exterior-air cells with a
//     main-body cell directly above the run (water over open air: the jet).
//  6. An overturn: at least `min_columns` adjacent overhung columns. Of the longest such run
//     (the offshore-most of equal ones), the toe is its offshore column (about where the
//     face is vertical; the first column whose gap reaches min_gap, so at most a cell
//     shoreward of the vertical point) and the tip its shoreward column; tip z is the centre
//     of the lowest main-body cell above the gap in the tip column (the jet's underside).
//  7. Enclosed pockets: the 4-connected components of air cells not reached in 4; the
//     largest of at least `min_pocket` cells is reported (its size and its shoreward
//     column). Once the jet lands, the air under it is such a pocket.
//  8. Crest: the highest particle of the main body.
//
// Episodes, one per wave (overturn_episodes): the series is cut into windows of one wave
// period starting a quarter period before its first overturn; the first overturned snapshot
// of a window starts an episode (so a jet's splash-up re-plunging, or the bore overturning
// again further up the beach, later in the same period does not start another); its plunge
// point x_p is the toe x at that first snapshot. Touchdown: the first later snapshot, before the next
// episode starts and within one period of this one's start, with no overturn and an
// enclosed pocket of at least min_pocket cells whose shoreward column lies shoreward of x_p; x_touchdown is the tip x of the last overturned
// snapshot before it (where the jet was last seen in the air), and the pocket's shoreward x
// at touchdown is kept beside it. An episode whose overturn starts before t_start is
// dropped (its first snapshot would not be its start).
#include <cstddef>
#include <limits>
#include <vector>

namespace surfsph::analysis {

namespace overturn_detail {
inline constexpr double nan = std::numeric_limits<double>::quiet_NaN();
}

// The definition above in one line (for reports).
inline constexpr const char* kOverturnDefinition =
    "fluid particles binned on cells of side `cell` in the window; main body = occupied cells 8-connected to the lowest occupied "
    "cell of each column below still-water level; ground = cells below a column's lowest main-body cell; exterior air = non-main-body, "
    "non-ground cells 4-connected to the window's top row; a column is overhung where >= min_gap exterior-air cells lie directly "
    "under a main-body cell; overturn = >= min_columns adjacent overhung columns (longest run): toe = its offshore column, tip = its "
    "shoreward column. Episode: the first overturned snapshot of each wave period (windows from T/4 before the first overturn); x_p = its toe x. Touchdown: "
    "first later snapshot (within the period) with no overturn and an enclosed air pocket (>= min_pocket cells, not 4-connected to the top) shoreward "
    "of x_p; x_touchdown = the tip x of the last overturned snapshot before it";

struct OverturnOptions {
  double x0 = 0, x1 = 1, z0 = 0, z1 = 1;  // the window, m
  double cell = 0.015;                    // cell side, m
  double seed_level = 0.5;                // z below which the main body is seeded (still-water level), m
  int min_gap = 2;                        // exterior-air cells under the jet
  int min_columns = 2;                    // adjacent overhung columns
  int min_pocket = 3;                     // cells of an enclosed pocket
};

// One snapshot. NaN / 0 where there is nothing to report.
struct Overturn {
  static constexpr double nan = overturn_detail::nan;
  int overhung_columns = 0;  // of the longest run (0: no overturn)
  double toe_x = nan, tip_x = nan, tip_z = nan;
  int pocket_cells = 0;      // the largest enclosed pocket (0: none of min_pocket cells)
  double pocket_x = nan;     // its shoreward column
  double crest_x = nan, crest_z = nan;  // the highest main-body particle
  bool overturned() const { return overhung_columns > 0; }
};

// The snapshot's overturn (steps 1-8) from the fluid particles' positions (any order; those
// outside the window are ignored). Throws std::invalid_argument for x and z of different
// lengths or bad options (an empty window, cell <= 0, more than 1e8 cells, counts < 1).
Overturn detect_overturn(const std::vector<double>& x, const std::vector<double>& z, const OverturnOptions& options);

struct OverturnSample {
  double t = 0;  // s
  Overturn o;
};

// One wave's overturn.
struct OverturnEpisode {
  static constexpr double nan = overturn_detail::nan;
  double t_start = 0;   // its first overturned snapshot
  double x_p = nan;     // the toe x there: the plunge point
  double crest_z = nan; // the crest's height then
  double t_last_overturned = nan;  // the last overturned snapshot before touchdown (or the episode's end)
  int max_overhung_columns = 0;
  double t_touchdown = nan;  // NaN: the jet was not seen landing (the series ended, or no pocket formed)
  double x_touchdown = nan;  // the tip x of the last overturned snapshot before touchdown
  double touchdown_pocket_x = nan;  // the enclosed pocket's shoreward x at touchdown
};

// Groups a series (t increasing) into episodes as described above; `period` is the wave
// period (s). Throws std::invalid_argument for t not increasing, a period <= 0 or min_pocket < 1.
std::vector<OverturnEpisode> overturn_episodes(const std::vector<OverturnSample>& series, double period, double t_start,
                                               int min_pocket = 3);

}  // namespace surfsph::analysis
