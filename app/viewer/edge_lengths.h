// The adaptive edge length L_g of a retiling, per vertex and per delivered face, for the L_g view
// (geometry/sizing.h describes the field).
//
// RetileResult::c_lengths has one entry per C vertex in the order the retiler made them: the
// growth appends a C vertex's position and its L_g together (retile/growth.cpp), so C vertices
// are, in vertex order, every vertex that is neither one of a component's three first vertices
// nor a hole's dummy vertex. Those two kinds get L.
#pragma once

#include <vector>

#include "sww.h"

namespace sww::viewer {

// L_g per vertex of result.mesh: c_lengths in order on the C vertices, result.edge_length on the
// first vertices and dummies. kInvalidArgument when the number of C vertices differs from
// c_lengths.size() (a result that did not come from the retiler).
Result<std::vector<double>> vertex_edge_lengths(const RetileResult& result);

// Per face of without_holes(result) (hole faces dropped, order kept): the mean of its vertices'
// L_g over L. `vertex_lengths` is vertex_edge_lengths(result).
std::vector<double> face_length_ratios(const RetileResult& result,
                                       const std::vector<double>& vertex_lengths);

}  // namespace sww::viewer
