// GLU's sampling rules: how many steps a Bezier piece of a curve or surface gets under the
// path-length, parametric-error and domain-distance methods (GLU 1.3 section 7.3, and the
// counting rules of the SGI/Mesa implementation that the tests compare against).
#pragma once

#include <vector>

#include "math/vec.h"

namespace strale::curves {

using math::Vec4;

enum class SamplingMethod {
  PathLength,             // screen-space length of each step <= sampling tolerance (pixels)
  ParametricError,        // screen-space distance to the true curve <= parametric tolerance
  DomainDistance,         // u_step (v_step) samples per unit of parameter
  ObjectPathLength,       // as PathLength, measured in object space
  ObjectParametricError,  // as ParametricError, measured in object space
};

struct SamplingRule {
  SamplingMethod method = SamplingMethod::PathLength;
  double sampling_tolerance = 50;     // GLU_SAMPLING_TOLERANCE
  double parametric_tolerance = 0.5;  // GLU_PARAMETRIC_TOLERANCE
  double u_step = 100, v_step = 100;  // GLU_U_STEP / GLU_V_STEP
  int max_subdivisions = 6;           // halvings allowed when a piece needs more than u_step
  // Reproduce Mesa GLU's behaviour for curves exactly (the oracle tests switch this on): a
  // piece still finer than 1/u_step after max_subdivisions halvings becomes one chord (Mesa
  // divides by a zero step there), the object-space methods ignore the tolerance and take
  // u_step steps per Bezier segment, the parametric error reads the sampling tolerance, and
  // rational curves hand homogeneous vertices. Off, Strale keeps to GLU 1.3's definitions.
  bool mesa_quirks = false;
  // Row-major 4x4 taking homogeneous object points to (pixel x * w, pixel y * w, 0, w);
  // identity for the object-space methods.
  double matrix[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
};

// The matrix gluLoadSamplingMatrices builds: GL column-major model-view and projection, and
// the viewport, whose width and height scale x and y by half (z is dropped).
void load_sampling_matrices(SamplingRule& rule, const float model[16], const float proj[16],
                            const int viewport[4]);

// A parameter interval sampled with `steps` equal steps (steps + 1 vertices).
struct CurvePiece {
  double u0, u1;
  int steps;
};

// Pieces for one Bezier segment (order = points.size()) over [u0, u1]. Path length and
// parametric error may halve the segment (up to max_subdivisions times) where the step would
// fall below 1/u_step of the piece; each piece then gets 1 + floor(range / stepsize) steps.
void curve_pieces(const std::vector<Vec4>& bezier, double u0, double u1, const SamplingRule& rule,
                  std::vector<CurvePiece>& out);

// Steps (nu, nv) for one Bezier patch of order_u x order_v homogeneous points (row i along
// u: net[i * order_v + j]) over ranges ru x rv. Domain distance gives max(1, floor(step *
// range)) per direction, as GLU does for untrimmed surfaces; path length bounds the first
// partials over the net; parametric error bounds the flat triangles' distance to the surface
// by the second partials and the twist, a third of the tolerance each.
void patch_steps(const std::vector<Vec4>& net, int order_u, int order_v, double ru, double rv,
                 const SamplingRule& rule, int& nu, int& nv);

}  // namespace strale::curves
