#include <deal.II/base/utilities.h>

#include <sulcus/base/input_error.h>
#include <sulcus/refinement/refinement_parameters.h>

namespace sulcus
{
  void
  RefinementParameters::declare_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Adaptive refinement");
    prm.declare_entry("Enable",
                      "false",
                      Patterns::Bool(),
                      "Refine and coarsen the mesh while growing (p4est, "
                      "hanging nodes), the displacement carried over by "
                      "interpolation and re-equilibrated at the same t.");
    prm.declare_entry("Criteria",
                      "layer, sulcus",
                      Patterns::MultipleSelection("layer|kelly|sulcus"),
                      "Which criteria mark cells: layer (cells across the "
                      "cortical thickness near the surface), kelly (gradient "
                      "jump error estimate), sulcus (elastic compression of "
                      "the growing layer). A cell is refined if any criterion "
                      "asks for it and coarsened only if all allow it.");
    prm.declare_entry("Interval",
                      "5",
                      Patterns::Integer(1),
                      "Adapt after every this many accepted growth steps.");
    prm.declare_entry("Minimum level",
                      "-1",
                      Patterns::Integer(-1, 30),
                      "Never coarsen below this level; -1 means the level "
                      "reached by the global refinements, so that the "
                      "vertices holding the rigid-body constraints persist.");
    prm.declare_entry("Maximum level",
                      "6",
                      Patterns::Integer(0, 30),
                      "Never refine beyond this level.");
    prm.declare_entry("Refine fraction",
                      "0.1",
                      Patterns::Double(0., 1.),
                      "kelly: fraction of the cells (largest estimates) "
                      "refined at each adaptation.");
    prm.declare_entry("Coarsen fraction",
                      "0.05",
                      Patterns::Double(0., 1.),
                      "kelly: fraction of the cells (smallest estimates) "
                      "that may be coarsened.");
    prm.declare_entry("Cells across thickness",
                      "3",
                      Patterns::Double(0.),
                      "layer: cells wanted across the thickness h(t), "
                      "measured along the surface normal.");
    prm.declare_entry("Layer depth",
                      "1.5",
                      Patterns::Double(0.),
                      "layer: the criterion holds within this many h(t) of "
                      "the outer surface.");
    prm.declare_entry("Compression excess",
                      "0.1",
                      Patterns::Double(0., 1.),
                      "sulcus: refine where the elastic compression "
                      "1 - σ_min(F G⁻¹) exceeds its mean over the layer band "
                      "by more than this; coarsening is allowed below half "
                      "of it.");
    prm.declare_entry("Adapt initial mesh",
                      "true",
                      Patterns::Bool(),
                      "Before growing, refine with the layer criterion for "
                      "h(0) until it holds.");
    prm.leave_subsection();
  }



  void
  RefinementParameters::parse_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Adaptive refinement");
    enabled = prm.get_bool("Enable");
    layer = kelly = sulcus = false;
    for (const auto &word : Utilities::split_string_list(prm.get("Criteria")))
    {
      layer |= word == "layer";
      kelly |= word == "kelly";
      sulcus |= word == "sulcus";
    }
    interval           = prm.get_integer("Interval");
    minimum_level      = prm.get_integer("Minimum level");
    maximum_level      = prm.get_integer("Maximum level");
    refine_fraction    = prm.get_double("Refine fraction");
    coarsen_fraction   = prm.get_double("Coarsen fraction");
    cells_across       = prm.get_double("Cells across thickness");
    layer_depth        = prm.get_double("Layer depth");
    compression_excess = prm.get_double("Compression excess");
    adapt_initial_mesh = prm.get_bool("Adapt initial mesh");
    prm.leave_subsection();

    if (enabled && !layer && !kelly && !sulcus)
      throw InputError("Adaptive refinement/Criteria",
                       "adaptive refinement is enabled but no criterion is "
                       "selected");
    if (refine_fraction + coarsen_fraction > 1.)
      throw InputError("Adaptive refinement/Coarsen fraction",
                       "refine and coarsen fractions add up to more than 1");
    if (enabled && layer && cells_across <= 0.)
      throw InputError("Adaptive refinement/Cells across thickness",
                       "the layer criterion needs a positive number of cells");
    if (minimum_level >= 0
        && static_cast<unsigned int>(minimum_level) > maximum_level)
      throw InputError("Adaptive refinement/Minimum level",
                       "the minimum level is above the maximum level");
  }
} // namespace sulcus
