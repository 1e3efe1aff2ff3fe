#pragma once
// Finite differences on the wet nodes of the background grid: the grid route to vorticity
// and the strain rate, from projected velocities.
//
// A derivative along x (or z) at a wet node uses its two wet neighbours (central, second
// order); next to a dry or solid node (the free surface, the bed) it is one-sided: three
// points (second order) where two wet nodes follow, two points (first order) where only
// one does. A wet node with no wet neighbour along an axis gets NaN and the result
// there is masked like a dry node.
#include <Eigen/Core>
#include <vector>

#include "grid/grid.hpp"

namespace surfsph::grid {

// d f / dx (axis 0) or d f / dz (axis 1) on wet nodes; NaN elsewhere.
Eigen::ArrayXd derivative(const GridSpec& g, const std::vector<NodeState>& state, const Eigen::ArrayXd& f, int axis);

// omega = du/dz - dw/dx (SPEC §2 sign: positive clockwise with x right, z up).
Eigen::ArrayXd vorticity(const GridSpec& g, const std::vector<NodeState>& state, const Eigen::ArrayXd& u,
                         const Eigen::ArrayXd& w);

// |S| = sqrt(2 S_ij S_ij), S_ij = (du_i/dx_j + du_j/dx_i) / 2: the strain-rate magnitude
// of the Smagorinsky closure.
Eigen::ArrayXd strain_rate(const GridSpec& g, const std::vector<NodeState>& state, const Eigen::ArrayXd& u,
                           const Eigen::ArrayXd& w);

}  // namespace surfsph::grid
