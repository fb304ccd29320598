// Internal to the sulcus-morph subcommands that map surfaces to the disk
// (diskmap in disk_commands.cc, similarity in similarity_command.cc): their
// options, making a surface a disk and mapping it, and the outputs both
// write. Not part of the library's interface, hence here and not under
// include/.

#ifndef sulcus_morph_disk_command_tools_h
#define sulcus_morph_disk_command_tools_h

#include <sulcus/base/command_line.h>
#include <sulcus/base/json_writer.h>
#include <sulcus/morph/command_tools.h>
#include <sulcus/morph/disk_map.h>
#include <sulcus/surface/triangle_mesh.h>

#include <map>
#include <memory>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace sulcus
{
  /** What the subcommands diskmap and similarity share. */
  namespace disk_command_tools
  {
    /**
     * Options of the subcommands that map surfaces to the disk (functions,
     * not globals: surface_flags lives in another file, whose static
     * initialisation may come later).
     */
    std::set<std::string>
    disk_flags();

    std::set<std::string>
    disk_options(const std::set<std::string> &more);

    /** The axis x, y or z named @p name, as 0, 1 or 2, for @p option. */
    unsigned int
    parse_axis(const std::string &name, const std::string &option);

    /** A surface made a disk for mapping, and what was changed. */
    struct PreparedDisk
    {
      std::unique_ptr<TriangleMesh> mesh;
      /** The vertices of the file (after mirroring), for landmarks. */
      std::vector<dealii::Point<3>> file_points;
      std::vector<std::string>      notes;
      std::map<std::string, double> seconds;
    };

    /** A disk map with its analysis, as diskmap and similarity need it. */
    struct MappedSurface
    {
      PreparedDisk                   prepared;
      command_tools::AnalysedSurface analysed;
      DiskMap                        map;
      DiskDistortion                 distortion;
    };

    /**
     * Read @p file (mirrored along the axis @p mirror if given), make it a
     * disk, map it and measure the map; the repairs are warned on stderr.
     */
    MappedSurface
    map_surface(const CommandLine &cl,
                const std::string &file,
                const std::string &mirror = "");

    /** The distortion of @p map, for the report. */
    JsonObject
    distortion_summary(const DiskMap &map, const DiskDistortion &d);

    /**
     * The exit code of a command whose disk maps of @p file fold @p flips
     * triangles over in all: 0 if none, else 3 after one error line. A
     * conformal parameterisation is a bijection; a map that still folds
     * after the untangling is written (to look at) but is not a result.
     */
    int
    fold_exit_code(const std::string &file, unsigned int flips);

    /**
     * The disk map as a mesh file (positions in the disk, the surface's
     * position as a vector field) and as a PNG coloured by SI, with curves.
     */
    void
    write_disk_outputs(
      const CommandLine                                &cl,
      const command_tools::AnalysedSurface             &s,
      const PlanarMap                                  &z,
      const DiskDistortion                             &d,
      const std::vector<std::vector<dealii::Point<3>>> &curves,
      const std::vector<std::pair<std::string, const std::vector<double> *>>
        &extra);
  } // namespace disk_command_tools
} // namespace sulcus

#endif
