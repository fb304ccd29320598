#ifndef sulcus_surface_surface_writer_h
#define sulcus_surface_surface_writer_h

#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>

#include <array>
#include <functional>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace sulcus
{
  /**
   * Writers shared by the simulator's deformed surface and sulcus-morph:
   * ASCII VTU and PLY of a surface with per-vertex data, and gnuplot runs
   * for PNG pictures. One place knows these formats.
   */
  struct PointData
  {
    std::vector<std::pair<std::string, const std::vector<double> *>> scalars;
    std::vector<
      std::pair<std::string, const std::vector<dealii::Tensor<1, 3>> *>>
      vectors;
  };

  /**
   * An UnstructuredGrid VTU with cells of @p nodes_per_cell vertices each
   * (listed one after the other in @p connectivity) and VTK type
   * @p cell_type (3 line, 5 triangle).
   */
  void
  write_vtu(std::ostream                        &out,
            const std::vector<dealii::Point<3>> &points,
            const std::vector<unsigned int>     &connectivity,
            unsigned int                         nodes_per_cell,
            unsigned int                         cell_type,
            const PointData                     &data = PointData());

  /** An ASCII PLY of triangles; scalars become double vertex properties. */
  void
  write_ply(std::ostream                                   &out,
            const std::vector<dealii::Point<3>>            &points,
            const std::vector<std::array<unsigned int, 3>> &triangles,
            const std::string                              &comment,
            const PointData                                &data = PointData());

  /**
   * A GIfTI file (gzipped base64, little-endian float32 and int32, as
   * FreeSurfer and Connectome Workbench write them): the point set and
   * triangles unless @p triangles is null, then one NIFTI_INTENT_SHAPE
   * array per scalar of @p data, named in its metadata. Vectors are not
   * written (GIfTI tools expect one value per vertex).
   */
  void
  write_gifti(std::ostream                                   &out,
              const std::vector<dealii::Point<3>>            &points,
              const std::vector<std::array<unsigned int, 3>> *triangles,
              const PointData                                &data);

  /**
   * A FreeSurfer binary triangle surface (big-endian, float32
   * coordinates), as lh.pial or lh.white are.
   */
  void
  write_freesurfer_surface(
    std::ostream                                   &out,
    const std::vector<dealii::Point<3>>            &points,
    const std::vector<std::array<unsigned int, 3>> &triangles);

  /**
   * A FreeSurfer curv file (current format: magic 0xFFFFFF, big-endian
   * float32 values) of a surface with @p n_faces faces.
   */
  void
  write_freesurfer_curv(std::ostream              &out,
                        const std::vector<double> &values,
                        std::size_t                n_faces);

  /**
   * Writes @p data to STEM.dat and runs gnuplot on the script that
   * @p script makes from that file's name; removes both files afterwards.
   * Returns false if gnuplot is not installed or fails. STEM must not
   * contain a single quote (the names are quoted with it).
   */
  bool
  run_gnuplot(const std::string                                     &stem,
              const std::string                                     &data,
              const std::function<std::string(const std::string &)> &script);
} // namespace sulcus

#endif
