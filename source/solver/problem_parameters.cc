#include <sulcus/physics/growth_law.h>
#include <sulcus/solver/manufactured_solution.h>
#include <sulcus/solver/problem_parameters.h>

namespace sulcus
{
  void
  ProblemParameters::declare_parameters(ParameterHandler &prm)
  {
    prm.declare_entry("Dimension",
                      "2",
                      Patterns::Integer(2, 3),
                      "2: plane-strain cross-section; 3: full 3D body.");
    prm.declare_entry("Output directory",
                      "",
                      Patterns::Anything(),
                      "Where results go; empty means output/<parameter file "
                      "stem>. The command-line option --output-dir wins.");
    prm.enter_subsection("Discretization");
    prm.declare_entry("Polynomial degree",
                      "1",
                      Patterns::Integer(1, 3),
                      "Degree of the Lagrange elements (Q1, Q2, Q3).");
    prm.leave_subsection();

    SceneParameters::declare_parameters(prm);
    CorticalProfile::declare_parameters(prm);
    GrowthLaw<2>::declare_parameters(prm);
    ManufacturedSolution<2>::declare_parameters(prm);
    NewtonParameters::declare_parameters(prm);
    StepParameters::declare_parameters(prm);
    LinearSolverParameters::declare_parameters(prm);
    OutputParameters::declare_parameters(prm);
    RefinementParameters::declare_parameters(prm);
  }



  void
  ProblemParameters::parse_parameters(ParameterHandler &prm)
  {
    dimension        = prm.get_integer("Dimension");
    output_directory = prm.get("Output directory");
    prm.enter_subsection("Discretization");
    degree = prm.get_integer("Polynomial degree");
    prm.leave_subsection();

    scene.parse_parameters(prm, dimension);
    profile.parse_parameters(prm);
    newton.parse_parameters(prm);
    steps.parse_parameters(prm);
    linear.parse_parameters(prm);
    output.parse_parameters(prm);
    adaptivity.parse_parameters(prm);
  }
} // namespace sulcus
