#ifndef sulcus_simulator_problem_parameters_h
#define sulcus_simulator_problem_parameters_h

#include <deal.II/base/parameter_handler.h>

#include <sulcus/base/parameter_reader.h>
#include <sulcus/geometry/initial_refinement.h>
#include <sulcus/physics/cortical_profile.h>
#include <sulcus/refinement/refinement_parameters.h>
#include <sulcus/simulator/checkpoint.h>

#include <string>

namespace sulcus
{
  using namespace dealii;

  /**
   * The parameters of a run that do not depend on the dimension: the
   * top-level entries (Dimension, Output directory), the discretisation,
   * the cortical profile, the initial and the adaptive refinement. The
   * parts that do (the scene, the growth law with its expressions of
   * x, y[, z], the model terms, the time integrator, the postprocessors)
   * parse their own subsections once the dimension is known
   * (Simulator<dim>); declare_parameters() declares all of them.
   */
  struct ProblemParameters
  {
    /** Declare every parameter of sulcus (for all dimensions). */
    static void
    declare_parameters(ParameterHandler &prm);

    void
    parse_parameters(ParameterHandler &prm);

    /**
     * Tell @p reader the parameters that have moved since earlier versions
     * of sulcus, so that an old file gets an error naming the new place.
     */
    static void
    declare_moved_parameters(ParameterReader &reader);

    unsigned int dimension = 2;
    std::string  output_directory;
    unsigned int degree = 1;

    CorticalProfile      profile;
    InitialRefinement    initial_refinement;
    RefinementParameters adaptivity;
    CheckpointParameters checkpoint;
  };
} // namespace sulcus

#endif
