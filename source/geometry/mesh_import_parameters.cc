#include <sulcus/base/input_error.h>
#include <sulcus/geometry/mesh_import.h>
#include <sulcus/surface/volume_mesh.h>

#include <cctype>
#include <cstdlib>

#include "mesh_import_tools.h"

namespace sulcus
{
  namespace
  {
    using namespace mesh_import_tools;

  } // namespace



  void
  MeshImportParameters::declare_parameters(ParameterHandler &prm)
  {
    prm.declare_entry("File",
                      "",
                      Patterns::Anything(),
                      "A closed brain surface (.off, .ply, .stl, .obj, .vtk, "
                      ".vtu) that is filled with graded hexahedra, or a "
                      "tetrahedral volume mesh (.msh Gmsh 2.2 or 4.1, ASCII "
                      "or binary; .mesh Medit or Netgen neutral, .neu; .vtk "
                      "or .vtu with tetrahedra) that is split into "
                      "hexahedra. $NAME and ${NAME} are replaced by "
                      "environment variables, e.g. ${SULCUS_DATA_DIR}/"
                      "yin2025/Human_wk23_whole.off.");
    prm.declare_entry("Unit scale",
                      "1",
                      Patterns::Double(0.),
                      "Factor from the file's units to the units of the "
                      "model, applied before normalisation (e.g. 0.001 for "
                      "a file in mm when the model is in m).");
    prm.declare_entry("Centre",
                      "true",
                      Patterns::Bool(),
                      "Move the centre of the bounding box to the origin.");
    prm.declare_entry("Normalisation axis",
                      "x",
                      Patterns::Selection("x|y|z|none"),
                      "Divide all coordinates by L0 = L/2, L the extent "
                      "along this axis (the paper's choice is x, "
                      "left-right), so that the cortical thickness and the "
                      "cell sizes below are in units of L0; 'none' keeps "
                      "the scaled file units.");
    prm.declare_entry("Model",
                      "whole",
                      Patterns::Selection("whole|left half|right half"),
                      "'whole': the body the surface bounds. 'left half' / "
                      "'right half': only the part below / above the "
                      "symmetry plane (x < 0 is left in the RAS convention "
                      "of MRI), cut by that plane, which becomes a sliding "
                      "boundary (zero normal displacement): the symmetry "
                      "condition of one hemisphere, which also keeps it "
                      "from crossing the midline. Only for surfaces.");
    prm.declare_entry("Symmetry axis",
                      "x",
                      Patterns::Selection("x|y|z"),
                      "Normal of the symmetry plane of a half model.");
    prm.declare_entry("Symmetry plane position",
                      "0",
                      Patterns::Double(),
                      "Position of the symmetry plane along its axis, after "
                      "centring and normalisation.");
    prm.declare_entry("Repair non-manifold edges",
                      "false",
                      Patterns::Bool(),
                      "Drop the smallest extra faces at edges shared by more "
                      "than two faces instead of refusing the surface.");
    prm.declare_entry("Keep largest component",
                      "false",
                      Patterns::Bool(),
                      "If the surface has several large components, mesh "
                      "the largest instead of refusing the file.");
    prm.declare_entry("Minimum component fraction",
                      "0.05",
                      Patterns::Double(0., 1.),
                      "Components with fewer faces than this fraction of "
                      "the largest are floating fragments: dropped with a "
                      "warning.");
    prm.declare_entry("Surface cell size",
                      "0.1",
                      Patterns::Double(0.),
                      "Edge length of the tetrahedra at the surface (after "
                      "normalisation). Each tetrahedron becomes four "
                      "hexahedra of about half this size.");
    prm.declare_entry("Interior cell size",
                      "0.3",
                      Patterns::Double(0.),
                      "Largest tetrahedron edge, reached deep inside.");
    prm.declare_entry("Fine band depth",
                      "0.1",
                      Patterns::Double(0.),
                      "Depth under the surface that keeps the surface cell "
                      "size (a few cortical thicknesses).");
    prm.declare_entry("Size grading",
                      "0.5",
                      Patterns::Double(0.),
                      "Growth of the tetrahedron size per unit depth below "
                      "the fine band.");
    prm.declare_entry("Surface smoothing",
                      "0",
                      Patterns::Integer(0, 1000),
                      "Passes of Taubin's λ|μ smoothing over the checked "
                      "input surface (after normalisation, before anything is "
                      "meshed): damps roughness of a few input edges, such as "
                      "the voxel terraces of a marching-cubes MRI surface, "
                      "that would otherwise seed folds of their own, while "
                      "the shape and the volume stay; how far the vertices "
                      "moved is reported. 0: the surface as read.");
    prm.declare_entry("Surface accuracy",
                      "0.1",
                      Patterns::Double(0.),
                      "Largest distance of the meshed surface from the input "
                      "surface, as a fraction of the surface cell size.");
    prm.enter_subsection("Cortex layers");
    prm.declare_entry("Enable",
                      "false",
                      Patterns::Bool(),
                      "Build layers of hexahedra through the cortex: the "
                      "filled mesh is shrunk away from the surface by the "
                      "Depth and the gap filled with Number of layers cells "
                      "under every surface quadrilateral, so that the cortex "
                      "is resolved across its thickness without cells that "
                      "small along it. The depth is reduced where a gyrus is "
                      "too narrow for it (reported). Layer cells have "
                      "material id 1.");
    prm.declare_entry("Number of layers",
                      "4",
                      Patterns::Integer(),
                      "Cells through the layered region (at least 1).");
    prm.declare_entry("Depth",
                      "0.075",
                      Patterns::Double(),
                      "Thickness of the layered region, after normalisation: "
                      "the initial cortical thickness h(0) or a little more, "
                      "at most half the inradius of the body.");
    prm.declare_entry("Grading",
                      "1",
                      Patterns::Double(),
                      "Thickness of each layer over that of the layer outside "
                      "it: 1 for equal layers, more than 1 for layers that are "
                      "thinnest at the surface (where the cortex thins to "
                      "h(1)).");
    prm.leave_subsection();
  }



  void
  MeshImportParameters::parse_parameters(ParameterHandler &prm)
  {
    const std::string mesh_file = prm.get("File");
    if (mesh_file.empty())
      throw InputError(path("File"), "Scene/Type = mesh needs a mesh File");
    file                       = expand_variables(mesh_file, path("File"));
    unit_scale                 = prm.get_double("Unit scale");
    centre                     = prm.get_bool("Centre");
    const std::string axis     = prm.get("Normalisation axis");
    normalisation_axis         = axis == "none" ? -1 : axis[0] - 'x';
    const std::string name     = prm.get("Model");
    model                      = name == "left half"    ? Model::left_half
                                 : name == "right half" ? Model::right_half
                                                        : Model::whole;
    symmetry_axis              = prm.get("Symmetry axis")[0] - 'x';
    symmetry_position          = prm.get_double("Symmetry plane position");
    repair.repair_non_manifold = prm.get_bool("Repair non-manifold edges");
    repair.keep_largest_only   = prm.get_bool("Keep largest component");
    repair.min_component_fraction
      = prm.get_double("Minimum component fraction");
    surface_cell_size  = prm.get_double("Surface cell size");
    interior_cell_size = prm.get_double("Interior cell size");
    fine_band          = prm.get_double("Fine band depth");
    grading            = prm.get_double("Size grading");
    surface_accuracy   = prm.get_double("Surface accuracy");
    smoothing_passes   = prm.get_integer("Surface smoothing");
    prm.enter_subsection("Cortex layers");
    layers.enabled   = prm.get_bool("Enable");
    const long count = prm.get_integer("Number of layers");
    layers.depth     = prm.get_double("Depth");
    layers.grading   = prm.get_double("Grading");
    prm.leave_subsection();
    const auto layer_path
      = [](const std::string &entry) { return path("Cortex layers/" + entry); };
    if (layers.enabled && count < 1)
      throw InputError(layer_path("Number of layers"),
                       "the number of cortex layers must be at least 1, not "
                         + std::to_string(count));
    layers.n_layers = std::max<long>(count, 1);
    if (layers.enabled && !(layers.depth > 0.))
      throw InputError(layer_path("Depth"),
                       "the depth of the cortex layers must be positive, not "
                         + format(layers.depth));
    if (layers.enabled && !(layers.grading > 0.))
      throw InputError(layer_path("Grading"),
                       "the grading of the cortex layers must be positive, "
                       "not "
                         + format(layers.grading));

    if (!(unit_scale > 0.))
      throw InputError(path("Unit scale"), "the unit scale must be positive");
    if (!(surface_cell_size > 0.))
      throw InputError(path("Surface cell size"),
                       "the surface cell size must be positive");
    if (interior_cell_size < surface_cell_size)
      throw InputError(path("Interior cell size"),
                       "the interior cell size (" + format(interior_cell_size)
                         + ") is smaller than the surface cell size ("
                         + format(surface_cell_size) + ")");
    if (!(surface_accuracy > 0.))
      throw InputError(path("Surface accuracy"),
                       "the surface accuracy must be positive");
    if (model != Model::whole && is_tet_mesh_file(file))
      throw InputError(path("Model"),
                       "a half model cuts a surface before meshing; '" + file
                         + "' is a volume mesh: use Model = whole");
    if (smoothing_passes > 0 && is_tet_mesh_file(file))
      throw InputError(path("Surface smoothing"),
                       "smoothing moves a surface before it is meshed; '" + file
                         + "' is a volume mesh: use 0");
  }
} // namespace sulcus
