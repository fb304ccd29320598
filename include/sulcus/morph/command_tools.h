#ifndef sulcus_morph_command_tools_h
#define sulcus_morph_command_tools_h

#include <sulcus/base/command_line.h>
#include <sulcus/base/json_writer.h>
#include <sulcus/base/wall_clock.h>
#include <sulcus/morph/curvature.h>
#include <sulcus/morph/surface_statistics.h>
#include <sulcus/surface/triangle_mesh.h>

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

    /** The repair options of @p cl (--keep-orientation, --repair, ...). */
    TriangleMesh::Options
    mesh_options(const CommandLine &cl);

    /** A TriangleMesh of @p surface; what was repaired is warned on stderr. */
    std::unique_ptr<TriangleMesh>
    checked_mesh(const SurfaceMesh           &surface,
                 const std::string           &file,
                 const TriangleMesh::Options &options);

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

    /**
     * Mean length of the first edge of each triangle: the length scale of
     * --noise and --pin-spacing.
     */
    double
    mean_edge_length(const std::vector<dealii::Point<3>>            &points,
                     const std::vector<std::array<unsigned int, 3>> &triangles);

    /**
     * Moves every point along its unit normal by @p amplitude times a
     * number drawn uniformly from [-1, 1], in point order from a Mersenne
     * twister seeded with @p seed (reproducible rough test surfaces).
     */
    void
    add_normal_noise(std::vector<dealii::Point<3>>           &points,
                     const std::vector<dealii::Tensor<1, 3>> &unit_normals,
                     double                                   amplitude,
                     unsigned int                             seed);

    /** Prints the JSON or, for people, one "key: value" line per entry. */
    void
    report(const CommandLine &cl, const JsonObject &j);
  } // namespace command_tools
} // namespace sulcus

#endif
