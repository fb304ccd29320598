#ifndef sulcus_morph_command_tools_h
#define sulcus_morph_command_tools_h

#include <sulcus/base/command_line.h>
#include <sulcus/base/json_writer.h>
#include <sulcus/morph/curvature.h>
#include <sulcus/morph/surface_statistics.h>
#include <sulcus/morph/triangle_mesh.h>

#include <chrono>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

namespace sulcus
{
  /**
   * What the sulcus-morph subcommands share: reading and repairing a
   * surface with the common options, its curvature fields, and the report
   * as JSON or as "key: value" lines.
   */
  namespace command_tools
  {
    using Clock = std::chrono::steady_clock;

    double
    seconds_since(Clock::time_point start);

    /** Options every subcommand that reads a surface understands. */
    extern const std::set<std::string> surface_flags;
    extern const std::set<std::string> surface_options;

    std::set<std::string>
    with(std::set<std::string> base, const std::set<std::string> &more);

    /** A surface read, repaired and analysed, as the subcommands need it. */
    struct AnalysedSurface
    {
      std::unique_ptr<TriangleMesh> mesh;
      CurvatureOptions              options;
      RescaleClip                   clip;
      CurvatureField                curvature;
      std::vector<double> shape_index, curvedness, rescaled, rescaled_unclipped,
        weights;
      std::map<std::string, double> seconds;
    };

    /** Reads @p file with the repair options of @p cl; warns on stderr. */
    std::unique_ptr<TriangleMesh>
    load_mesh(const CommandLine             &cl,
              const std::string             &file,
              std::map<std::string, double> &seconds);

    /** Curvature fields of @p mesh with the options of @p cl. */
    AnalysedSurface
    analyse(const CommandLine &cl, std::unique_ptr<TriangleMesh> mesh);

    /** load_mesh() and analyse(). */
    AnalysedSurface
    analyse(const CommandLine &cl, const std::string &file);

    /** SI, Hrescaled, H, K or curvedness; InputError for other names. */
    const std::vector<double> &
    field_values(const AnalysedSurface &s, const std::string &field);

    JsonObject
    mesh_summary(const TriangleMesh &mesh);

    JsonObject
    curvature_summary(const AnalysedSurface &s);

    /** With --timings: per-phase seconds and peak memory. */
    void
    add_timings(const CommandLine                   &cl,
                const std::map<std::string, double> &seconds,
                JsonObject                          &j);

    /** Prints the JSON or, for people, one "key: value" line per entry. */
    void
    report(const CommandLine &cl, const JsonObject &j);
  } // namespace command_tools
} // namespace sulcus

#endif
