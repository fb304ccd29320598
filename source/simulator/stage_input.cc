#include <sulcus/base/input_error.h>
#include <sulcus/simulator/stage_input.h>
#include <sulcus/solver/time_integrator.h>

#include <fstream>
#include <sstream>

namespace sulcus
{
  void
  StageDescription::declare_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Stage");
    prm.declare_entry(
      "Start",
      "scene",
      Patterns::Selection("scene|continue|reset|reset with stress"),
      "How the stage begins. scene: a fresh, stress-free body made by the "
      "stage's own Scene (a later MRI: its Scene/Mesh/File), growing from "
      "t = 0 to its End time (step-wise growth). reset: the previous "
      "stage's deformed body, on its mesh, as a new stress-free reference "
      "with the stage's own model, from t = 0 (Q1 without adaptive "
      "refinement, where the moved cell corners are the deformed body; "
      "it keeps the previous Scene and Mesh refinement). reset with "
      "stress: the same new reference, but each material point keeps the "
      "elastic distortion of the previous stage's end as a pre-strain, so "
      "the body starts in the previous stage's stressed equilibrium and "
      "grows on with the stage's own thickness and growth (the continuous "
      "model on the deformed shape). continue: the "
      "previous stage's state carried on (mesh, displacement, growth, step "
      "control), the clock going on to the End time, which must be later "
      "than the previous one; such a stage sets nothing but its End time. "
      "The top level of the file is stage 1, which starts from its scene; "
      "later stages are blocks 'subsection Stage 2' ... 'end', "
      "'subsection Stage 3' ... at the top level, holding the entries of "
      "this subsection and the subsections whose entries they change. "
      "Each stage inherits every entry of the stage before it.");
    prm.declare_entry(
      "Registration",
      "auto",
      Patterns::Selection("auto|none|rigid|rigid and scale"),
      "How a stage that starts from its scene is placed onto the previous "
      "stage's deformed outer surface: an iterated closest-point fit of "
      "the new outer surface (rotation and translation; a half brain is "
      "only translated in its plane; 'rigid and scale' scales it too, and "
      "the stage's lengths, such as the thickness, are then in the placed "
      "coordinates). auto: rigid for an imported brain, none for a "
      "built-in scene, which cannot be moved. The fit is logged. Stages "
      "that do not start from their scene, and the first, ignore it.");
    prm.leave_subsection();
  }



  void
  StageDescription::parse_parameters(ParameterHandler &prm, const bool first)
  {
    end_time = TimeIntegrator<2>::parse_end_time(prm);
    prm.enter_subsection("Scene");
    const bool imported = prm.get("Type") == "mesh";
    prm.leave_subsection();
    prm.enter_subsection("Stage");
    const std::string from  = prm.get("Start");
    const std::string place = prm.get("Registration");
    prm.leave_subsection();
    start       = from == "continue" ? Start::previous
                  : from == "reset" || from == "reset with stress" ? Start::reset
                                                                   : Start::scene;
    keep_stress = from == "reset with stress";
    if (first && start != Start::scene)
      throw InputError("Stage/Start",
                       "the first stage has no previous stage to " + from
                         + ": it starts from its scene");
    // Only a later stage from its scene is placed (a later stage may
    // inherit the entry from one that was).
    if (place == "auto" || first || start != Start::scene)
      registration = (first || !imported || start != Start::scene)
                       ? Registration::none
                       : Registration::rigid;
    else if (place == "none")
      registration = Registration::none;
    else if (!imported)
      throw InputError("Stage/Registration",
                       "only an imported brain (Scene/Type = mesh) can be "
                       "placed onto the previous stage; set Registration "
                       "= none");
    else
      registration = place == "rigid" ? Registration::rigid
                                      : Registration::rigid_and_scale;
  }



  std::unique_ptr<ParameterHandler>
  declared_parameters()
  {
    auto prm = std::make_unique<ParameterHandler>();
    ProblemParameters::declare_parameters(*prm);
    return prm;
  }



  namespace
  {
    /**
     * A handler and reader for one stage, the file read into them; the
     * blocks of the stages before it (up to @p blocks) applied on top.
     * Returns what the last block set.
     */
    std::vector<std::pair<std::string, unsigned int>>
    make_stage(StageInput        &stage,
               const std::string &text,
               const std::string &name,
               const unsigned int blocks)
    {
      stage.prm    = declared_parameters();
      stage.reader = std::make_unique<ParameterReader>(*stage.prm);
      ProblemParameters::declare_moved_parameters(*stage.reader);
      stage.reader->read_string(text, name);
      std::vector<std::pair<std::string, unsigned int>> set;
      for (unsigned int b = 0; b < blocks; ++b)
        set = stage.reader->apply_stage_block(stage.reader->stage_blocks()[b]);
      stage.number = blocks + 1;
      return set;
    }
  } // namespace



  std::vector<StageInput>
  read_stages(const std::string &text, const std::string &name)
  {
    std::vector<StageInput> stages(1);
    make_stage(stages[0], text, name, 0);
    const unsigned int n = 1 + stages[0].reader->stage_blocks().size();
    stages.resize(n);
    for (unsigned int k = 0; k < n; ++k)
    {
      StageInput &stage = stages[k];
      const auto  set = k == 0 ? std::vector<std::pair<std::string, unsigned>>()
                               : make_stage(stage, text, name, k);
      const ParameterReader &reader = *stage.reader;
      try
      {
        stage.parameters.parse_parameters(*stage.prm);
        stage.description.parse_parameters(*stage.prm, k == 0);
      }
      catch (const InputError &e)
      {
        throw reader.locate(e);
      }
      if (k == 0)
        continue;
      const auto refuse = [&](const std::string &path, const std::string &what)
      {
        throw InputError(name,
                         reader.line_of(path),
                         "stage " + std::to_string(k + 1) + ": " + what);
      };
      const StageInput &before = stages[k - 1];
      if (stage.description.start == StageDescription::Start::reset)
      {
        // Its mesh is the previous stage's, moved.
        for (const auto &[path, line] : set)
          if (path.rfind("Scene/", 0) == 0
              || path.rfind("Mesh refinement/", 0) == 0
              || path.rfind("Discretization/", 0) == 0)
            refuse(path,
                   "a reset stage keeps the previous stage's mesh; to "
                   "change '"
                     + path + "', start it from its scene (Start = scene)");
        stage.prm->enter_subsection("Growth");
        const bool labels = !stage.prm->get("Growth mask data").empty();
        stage.prm->leave_subsection();
        if (labels)
          refuse("Growth/Growth mask data",
                 "a reset stage's reference is the deformed body, which the "
                 "vertices of the surface file no longer describe; use an "
                 "expression mask (Growth/Growth mask) or start the stage "
                 "from its scene");
        if (stage.parameters.adaptivity.enabled)
          refuse("Adaptive refinement/Enable",
                 "a reset stage cannot refine adaptively (a refined cell "
                 "would need the deformed shape between its corners)");
        if (stage.parameters.degree > 1)
          refuse("Discretization/Polynomial degree",
                 "a reset stage needs Q1: its new reference is the moved "
                 "cell corners, the deformed body only for Q1");
      }
      if (stage.description.start == StageDescription::Start::previous)
      {
        for (const auto &[path, line] : set)
          if (path != "Stage/Start" && path != "Time integration/End time")
            refuse(path,
                   "a stage that continues the previous one sets only "
                   "its Time integration/End time; to change '"
                     + path + "', start it from its scene (Start = scene)");
        if (!(stage.description.end_time > before.description.end_time + 1e-12))
        {
          std::ostringstream end;
          end << before.description.end_time;
          refuse("Time integration/End time",
                 "a stage that continues the previous one must end later "
                 "than it (End time "
                   + end.str() + ")");
        }
      }
    }
    return stages;
  }



  std::vector<StageInput>
  read_stages(const std::string &file)
  {
    std::ifstream in(file);
    if (!in)
      throw InputError(file, 0, "cannot open the parameter file");
    std::ostringstream text;
    text << in.rdbuf();
    return read_stages(text.str(), file);
  }
} // namespace sulcus
