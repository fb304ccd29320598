#ifndef sulcus_geometry_mesh_import_h
#define sulcus_geometry_mesh_import_h

#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/point.h>
#include <deal.II/grid/tria_description.h>

#include <sulcus/geometry/cortex_layers.h>
#include <sulcus/surface/repair_options.h>

#include <array>
#include <string>
#include <vector>

namespace sulcus
{
  using namespace dealii;

  /**
   * How a mesh file becomes the coarse mesh of a scene (parameter
   * subsection "Scene/Mesh"): units, centring and normalisation, which part
   * of the brain is modelled, how defects are treated, and the cell sizes of
   * the volume mesh filled into a surface.
   */
  struct MeshImportParameters
  {
    enum class Model
    {
      whole,
      left_half,
      right_half
    };

    /** Declare the entries in the current subsection (Scene/Mesh). */
    static void
    declare_parameters(ParameterHandler &prm);

    /**
     * Parse them from the current subsection; the File has its $VARIABLES
     * expanded.
     */
    void
    parse_parameters(ParameterHandler &prm);

    std::string file;
    double      unit_scale = 1.;
    bool        centre     = true;
    /** Axis whose half-extent becomes the unit length; -1: none. */
    int                  normalisation_axis = 0;
    Model                model              = Model::whole;
    unsigned int         symmetry_axis      = 0;
    double               symmetry_position  = 0.;
    SurfaceRepairOptions repair;
    double               surface_cell_size  = 0.1;
    double               interior_cell_size = 0.3;
    double               fine_band          = 0.1;
    double               grading            = 0.5;
    double               surface_accuracy   = 0.1;
    /** Taubin passes over the checked input surface before meshing. */
    unsigned int smoothing_passes = 0;
    /** Subsection Cortex layers: hexahedra through the cortex. */
    CortexLayerParameters layers;
  };

  /**
   * The result of importing: a hexahedral coarse mesh, the input surface
   * (after repair and normalisation) that refined boundary points are
   * projected onto, and a report of everything done to the file.
   */
  struct ImportedMesh
  {
    std::vector<Point<3>>                vertices;
    std::vector<CellData<3>>             cells;
    std::vector<std::array<Point<3>, 3>> surface;
    /**
     * Where a point x of the file is in the mesh: file_scale x +
     * file_shift (the unit scale, centring and normalisation), for data
     * given at the file's vertices.
     */
    double       file_scale = 1.;
    Tensor<1, 3> file_shift;
    /** For a half brain: its symmetry plane x_axis = position. */
    unsigned int symmetry_axis     = 0;
    double       symmetry_position = 0.;
    bool         has_symmetry      = false;
    /** One line per step: what was read, checked, repaired, meshed. */
    std::vector<std::string> report;
  };

  /**
   * Read a brain surface (OFF, PLY, STL, OBJ, VTK, VTU) or a tetrahedral
   * volume mesh (Gmsh .msh, Medit or Netgen neutral .mesh, VTK), check and
   * repair it, scale it, optionally keep one half, fill a surface with
   * graded tetrahedra and split those into hexahedra, and optionally
   * insert layers of hexahedra through the cortex (insert_cortex_layers()).
   *
   * A surface must be closed, manifold (non-manifold edges are refused
   * unless repair is asked for), of one large component (floating fragments
   * below the component fraction are dropped with a report line; two large
   * ones are refused unless the largest is to be kept) and free of
   * self-intersections; it is oriented outwards. Coincident vertices are
   * merged first. Every refusal is an InputError naming the file and the
   * entity.
   */
  ImportedMesh
  import_mesh(const MeshImportParameters &parameters);

  /**
   * import_mesh() on rank 0 of @p comm (meshing is serial and need not be
   * repeated), the result broadcast to all ranks. An InputError on rank 0
   * is broadcast too and thrown on every rank, so that no rank waits for
   * a mesh that will not come.
   */
  ImportedMesh
  import_mesh(const MeshImportParameters &parameters, MPI_Comm comm);

  /**
   * What --validate does with a mesh file: read it and run the checks of
   * import_mesh() up to, not including, the volume meshing (on rank 0,
   * errors thrown on all ranks). Returns the report.
   */
  std::vector<std::string>
  check_mesh_file(const MeshImportParameters &parameters, MPI_Comm comm);
} // namespace sulcus

#endif
