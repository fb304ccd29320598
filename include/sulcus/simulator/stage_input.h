#ifndef sulcus_simulator_stage_input_h
#define sulcus_simulator_stage_input_h

#include <deal.II/base/parameter_handler.h>

#include <sulcus/base/parameter_reader.h>
#include <sulcus/simulator/problem_parameters.h>
#include <sulcus/simulator/stage.h>

#include <memory>
#include <string>
#include <vector>

namespace sulcus
{
  /**
   * The parameters of one stage of a run: the file with the blocks of the
   * stages up to this one read on top of it (ParameterReader), in a
   * handler and reader of its own, so that an error found later names the
   * line that set the entry.
   */
  struct StageInput
  {
    std::unique_ptr<ParameterHandler> prm;
    std::unique_ptr<ParameterReader>  reader;
    ProblemParameters                 parameters;
    StageDescription                  description;
    /** The number of the stage in the file (1 for the top level). */
    unsigned int number = 1;
  };

  /** A handler with every parameter of sulcus declared. */
  std::unique_ptr<ParameterHandler>
  declared_parameters();

  /**
   * Read the parameter file @p file: stage 1 from its top level, and a
   * stage for each of its blocks `subsection Stage N`, which inherits the
   * entries of the stage before it and changes those it sets. Every stage
   * is parsed and checked here, before anything runs; a stage that
   * continues the previous one may set only its end time. Throws an
   * InputError with file and line.
   */
  std::vector<StageInput>
  read_stages(const std::string &file);

  /** The same from a text (tests); @p name stands for the file. */
  std::vector<StageInput>
  read_stages(const std::string &text, const std::string &name);
} // namespace sulcus

#endif
