#include <sulcus/geometry/scene.h>
#include <sulcus/model/manufactured_solution.h>
#include <sulcus/model/term.h>
#include <sulcus/physics/growth_law.h>
#include <sulcus/postprocess/output_schedule.h>
#include <sulcus/postprocess/postprocessor_list.h>
#include <sulcus/simulator/problem_parameters.h>
#include <sulcus/simulator/stage.h>
#include <sulcus/solver/time_integrator.h>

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

    Scene<2>::declare_parameters(prm);
    InitialRefinement::declare_parameters(prm);
    CorticalProfile::declare_parameters(prm);
    GrowthLaw<2>::declare_parameters(prm);
    ManufacturedSolution<2>::declare_parameters(prm);
    PluginList<Term<2>>::declare_parameters(prm);
    TimeIntegrator<2>::declare_parameters(prm);
    OutputSchedule::declare_parameters(prm);
    PostprocessorList<2>::declare_parameters(prm);
    RefinementParameters::declare_parameters(prm);
    CheckpointParameters::declare_parameters(prm);
    StageDescription::declare_parameters(prm);
  }



  void
  ProblemParameters::declare_moved_parameters(ParameterReader &reader)
  {
    // Each scene has its own subsection (doc/architecture.md).
    reader.add_moved("Scene/Semi-axes", "Scene/Ellipsoid/Semi-axes");
    reader.add_moved("Scene/Layer width", "Scene/Layer/Width");
    reader.add_moved("Scene/Layer depth", "Scene/Layer/Depth");
    reader.add_moved("Scene/Lateral boundary", "Scene/Layer/Lateral boundary");
    reader.add_moved("Scene/Mesh file", "Scene/Mesh/File");
    reader.add_moved("Mesh import", "Scene/Mesh");
    // The time loop is one of several integrators.
    reader.add_moved("Time stepping", "Time integration");
  }



  void
  ProblemParameters::parse_parameters(ParameterHandler &prm)
  {
    dimension        = prm.get_integer("Dimension");
    output_directory = prm.get("Output directory");
    prm.enter_subsection("Discretization");
    degree = prm.get_integer("Polynomial degree");
    prm.leave_subsection();

    initial_refinement.parse_parameters(prm);
    profile.parse_parameters(prm);
    adaptivity.parse_parameters(prm);
    checkpoint.parse_parameters(prm);
  }
} // namespace sulcus
