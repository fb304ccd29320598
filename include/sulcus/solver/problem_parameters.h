#ifndef sulcus_solver_problem_parameters_h
#define sulcus_solver_problem_parameters_h

#include <deal.II/base/parameter_handler.h>

#include <sulcus/geometry/scene.h>
#include <sulcus/physics/cortical_profile.h>
#include <sulcus/refinement/refinement_parameters.h>
#include <sulcus/solver/solver_parameters.h>

#include <string>

namespace sulcus
{
  using namespace dealii;

  /**
   * All parameters of a run that do not depend on the dimension, with the
   * top-level entries (Dimension, Output directory) and the discretisation.
   * The dimension-dependent ones (the growth law with its mask expression
   * of x, y[, z]) are parsed by GrowthProblem<dim> itself.
   */
  struct ProblemParameters
  {
    /** Declare every parameter of sulcus (for all dimensions). */
    static void
    declare_parameters(ParameterHandler &prm);

    void
    parse_parameters(ParameterHandler &prm);

    unsigned int dimension = 2;
    std::string  output_directory;
    unsigned int degree = 1;

    SceneParameters        scene;
    CorticalProfile        profile;
    NewtonParameters       newton;
    StepParameters         steps;
    LinearSolverParameters linear;
    OutputParameters       output;
    RefinementParameters   adaptivity;
  };
} // namespace sulcus

#endif
