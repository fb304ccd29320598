#ifndef sulcus_refinement_refinement_parameters_h
#define sulcus_refinement_refinement_parameters_h

#include <deal.II/base/parameter_handler.h>

namespace sulcus
{
  using namespace dealii;

  /**
   * Adaptive refinement during growth (subsection "Adaptive refinement").
   * Three criteria, each selectable (see RefinementStrategy):
   *
   * - layer: at least N cells across the current cortical thickness h(t)
   *   within c·h(t) of the outer surface, because the folding wavelength
   *   scales with h and a layer resolved by fewer cells cannot bend;
   * - kelly: the jump of the displacement gradient across faces
   *   (KellyErrorEstimator), weighted by the local stiffness, as an
   *   estimate of the error in the energy norm; a fixed fraction of the
   *   cells with the largest estimate is refined, of the smallest coarsened;
   * - sulcus: the elastic compression 1 - σ_min(F G⁻¹) of the growing layer,
   *   which concentrates where a sulcus is forming well before the surface
   *   has a sharp crease; cells whose compression exceeds the mean of the
   *   layer by more than a margin are refined.
   */
  struct RefinementParameters
  {
    static void
    declare_parameters(ParameterHandler &prm);
    void
    parse_parameters(ParameterHandler &prm);

    bool enabled = false;
    bool layer   = true;
    bool kelly   = false;
    bool sulcus  = true;
    /** Adapt after every this many accepted steps. */
    unsigned int interval = 5;
    /** Coarsest level allowed; -1: the level of the globally refined mesh. */
    int          minimum_level      = -1;
    unsigned int maximum_level      = 6;
    double       refine_fraction    = 0.1;
    double       coarsen_fraction   = 0.05;
    double       cells_across       = 3.;
    double       layer_depth        = 1.5;
    double       compression_excess = 0.1;
    /** Before growing, refine with the layer criterion until it holds. */
    bool adapt_initial_mesh = true;
  };
} // namespace sulcus

#endif
