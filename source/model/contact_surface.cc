#include <deal.II/base/mpi.h>

#include <sulcus/base/mpi_gather.h>
#include <sulcus/geometry/outward_face.h>
#include <sulcus/model/contact_surface.h>
#include <sulcus/model/discretisation.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace sulcus
{
  template <int dim>
  void
  ContactSurface<dim>::reinit(const Discretisation<dim>          &disc,
                              const std::set<types::boundary_id> &ids)
  {
    comm                                    = disc.comm;
    constexpr unsigned                   nv = (dim == 2 ? 2 : 4);
    std::vector<types::global_dof_index> keys, vertex_dofs, line_dofs;
    std::vector<double>                  coordinates, line_weights;
    std::set<types::global_dof_index>    listed;
    for (const auto &cell : disc.dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        for (const unsigned int f : cell->face_indices())
          if (cell->face(f)->at_boundary()
              && ids.count(cell->face(f)->boundary_id()) > 0)
          {
            const auto face  = cell->face(f);
            const auto order = outward_face_vertices(cell, f);
            for (const unsigned int v : order)
            {
              keys.push_back(face->vertex_dof_index(v, 0));
              for (unsigned int c = 0; c < dim; ++c)
              {
                const auto dof = face->vertex_dof_index(v, c);
                vertex_dofs.push_back(dof);
                coordinates.push_back(face->vertex(v)[c]);
                if (disc.owned_dofs.is_element(dof)
                    && disc.constraints.is_constrained(dof)
                    && listed.insert(dof).second)
                {
                  const auto *entries
                    = disc.constraints.get_constraint_entries(dof);
                  line_dofs.push_back(dof);
                  line_dofs.push_back(entries ? entries->size() : 0);
                  if (entries)
                    for (const auto &[parent, weight] : *entries)
                    {
                      line_dofs.push_back(parent);
                      line_weights.push_back(weight);
                    }
                }
              }
            }
          }

    // One message per rank: [number of face vertices, their first DoFs,
    // all their DoFs, constraint lines] and [coordinates, weights].
    std::vector<types::global_dof_index> integers
      = {static_cast<types::global_dof_index>(keys.size())};
    integers.insert(integers.end(), keys.begin(), keys.end());
    integers.insert(integers.end(), vertex_dofs.begin(), vertex_dofs.end());
    integers.insert(integers.end(), line_dofs.begin(), line_dofs.end());
    coordinates.insert(coordinates.end(),
                       line_weights.begin(),
                       line_weights.end());
    const auto all
      = Utilities::MPI::all_gather(comm, std::make_pair(integers, coordinates));

    x.clear();
    X.clear();
    dofs_of.clear();
    faces.clear();
    constraint_lines.clear();
    std::map<types::global_dof_index, unsigned int> index;
    for (const auto &[rank_integers, rank_doubles] : all)
    {
      const std::size_t n_keys     = rank_integers[0];
      const auto *const rank_keys  = rank_integers.data() + 1;
      const auto *const rank_dofs  = rank_keys + n_keys;
      const auto *const rank_lines = rank_dofs + n_keys * dim;
      const std::size_t n_lines = rank_integers.size() - 1 - n_keys * (dim + 1);
      const double     *rank_coordinates = rank_doubles.data();
      const double     *rank_weights     = rank_coordinates + n_keys * dim;
      for (std::size_t i = 0; i < n_keys; i += nv)
      {
        std::array<unsigned int, nv> quad;
        for (unsigned int v = 0; v < nv; ++v)
        {
          const auto [it, inserted] = index.emplace(rank_keys[i + v], X.size());
          if (inserted)
          {
            Point<dim>                               p;
            std::array<types::global_dof_index, dim> d;
            for (unsigned int c = 0; c < dim; ++c)
            {
              p[c] = rank_coordinates[(i + v) * dim + c];
              d[c] = rank_dofs[(i + v) * dim + c];
            }
            X.push_back(p);
            dofs_of.push_back(d);
          }
          quad[v] = it->second;
        }
        if constexpr (dim == 2)
          faces.push_back({{quad[0], quad[1]}});
        else
        {
          // deal.II's quad vertex order is lexicographic: 0 1 / 2 3.
          faces.push_back({{quad[0], quad[1], quad[3]}});
          faces.push_back({{quad[0], quad[3], quad[2]}});
        }
      }
      for (std::size_t i = 0, w = 0; i < n_lines;)
      {
        auto             &line = constraint_lines[rank_lines[i]];
        const std::size_t n    = rank_lines[i + 1];
        for (std::size_t k = 0; k < n; ++k, ++w)
          line.emplace_back(rank_lines[i + 2 + k], rank_weights[w]);
        i += 2 + n;
      }
    }
    x = X;

    const unsigned int n = X.size();
    faces_of.assign(n, {});
    spacing_of.assign(n, std::numeric_limits<double>::max());
    measure_of.assign(n, 0.);
    for (unsigned int f = 0; f < faces.size(); ++f)
    {
      const Face &t = faces[f];
      double      measure;
      if constexpr (dim == 2)
        measure = X[t[0]].distance(X[t[1]]);
      else
        measure
          = 0.5 * cross_product_3d(X[t[1]] - X[t[0]], X[t[2]] - X[t[0]]).norm();
      for (unsigned int k = 0; k < dim; ++k)
      {
        faces_of[t[k]].push_back(f);
        measure_of[t[k]] += measure / dim;
        // The two edges of the face at this vertex (one in 2D).
        for (unsigned int l = 0; l < dim; ++l)
          if (l != k)
          {
            spacing_of[t[k]]
              = std::min(spacing_of[t[k]], X[t[k]].distance(X[t[l]]));
          }
      }
    }
    // A hanging vertex sits on the edge of a coarser face between its two
    // parents: that face touches it.
    std::map<types::global_dof_index, unsigned int> vertex_of;
    for (unsigned int v = 0; v < n; ++v)
      vertex_of[dofs_of[v][0]] = v;
    touching_of = faces_of;
    for (unsigned int v = 0; v < n; ++v)
    {
      const auto line = constraint_lines.find(dofs_of[v][0]);
      if (line == constraint_lines.end() || line->second.size() != 2
          || std::abs(line->second[0].second - 0.5) > 1e-12
          || std::abs(line->second[1].second - 0.5) > 1e-12)
        continue;
      const auto p = vertex_of.find(line->second[0].first),
                 q = vertex_of.find(line->second[1].first);
      if (p == vertex_of.end() || q == vertex_of.end())
        continue;
      for (const unsigned int f : faces_of[p->second])
        if (std::find(faces[f].begin(), faces[f].end(), q->second)
            != faces[f].end())
          touching_of[v].push_back(f);
      std::sort(touching_of[v].begin(), touching_of[v].end());
    }
    owned.assign(n, 0);
    owned_vertices.clear();
    for (unsigned int v = 0; v < n; ++v)
    {
      if (disc.owned_dofs.is_element(dofs_of[v][0]))
      {
        owned[v] = 1;
        owned_vertices.push_back(v);
      }
    }
  }



  template <int dim>
  void
  ContactSurface<dim>::update(const TrilinosWrappers::MPI::Vector &u)
  {
    std::vector<double> local;
    local.reserve(owned_vertices.size() * (dim + 1));
    for (const unsigned int v : owned_vertices)
    {
      local.push_back(v);
      for (unsigned int c = 0; c < dim; ++c)
        local.push_back(u(dofs_of[v][c]));
    }
    // Every step: raw doubles, not deal.II's compressed serialisation.
    const std::vector<double> all = all_gather_doubles(comm, local);
    for (std::size_t i = 0; i < all.size(); i += dim + 1)
    {
      const unsigned int v = static_cast<unsigned int>(all[i]);
      for (unsigned int c = 0; c < dim; ++c)
        x[v][c] = X[v][c] + all[i + 1 + c];
    }
  }



  template <int dim>
  const std::vector<unsigned int> &
  ContactSurface<dim>::faces_touching(const unsigned int v) const
  {
    return touching_of[v];
  }



  template <int dim>
  bool
  ContactSurface<dim>::touch(const unsigned int f, const unsigned int g) const
  {
    const auto on = [this](const unsigned int a, const unsigned int b)
    {
      for (const unsigned int v : faces[a])
        if (std::binary_search(touching_of[v].begin(), touching_of[v].end(), b))
          return true;
      return false;
    };
    return on(f, g) || on(g, f);
  }



  template <int dim>
  unsigned int
  ContactSurface<dim>::n_vertices() const
  {
    return X.size();
  }



  template <int dim>
  unsigned int
  ContactSurface<dim>::n_faces() const
  {
    return faces.size();
  }



  template <int dim>
  const typename ContactSurface<dim>::Face &
  ContactSurface<dim>::face(const unsigned int f) const
  {
    return faces[f];
  }



  template <int dim>
  const std::vector<unsigned int> &
  ContactSurface<dim>::faces_at(const unsigned int v) const
  {
    return faces_of[v];
  }



  template <int dim>
  const Point<dim> &
  ContactSurface<dim>::position(const unsigned int v) const
  {
    return x[v];
  }



  template <int dim>
  const Point<dim> &
  ContactSurface<dim>::reference(const unsigned int v) const
  {
    return X[v];
  }



  template <int dim>
  types::global_dof_index
  ContactSurface<dim>::dof(const unsigned int v, const unsigned int c) const
  {
    return dofs_of[v][c];
  }



  template <int dim>
  bool
  ContactSurface<dim>::is_owned(const unsigned int v) const
  {
    return owned[v] != 0;
  }



  template <int dim>
  double
  ContactSurface<dim>::spacing(const unsigned int v) const
  {
    return spacing_of[v];
  }



  template <int dim>
  double
  ContactSurface<dim>::tributary_measure(const unsigned int v) const
  {
    return measure_of[v];
  }



  template <int dim>
  void
  ContactSurface<dim>::set_lengths(const unsigned int v,
                                   const double       spacing,
                                   const double       measure)
  {
    spacing_of[v] = spacing;
    measure_of[v] = measure;
  }



  template <int dim>
  std::vector<types::global_dof_index>
  ContactSurface<dim>::condensed_dofs(
    const std::vector<types::global_dof_index> &dofs) const
  {
    std::vector<types::global_dof_index> result;
    for (const auto d : dofs)
    {
      const auto line = constraint_lines.find(d);
      if (line == constraint_lines.end())
        result.push_back(d);
      else
        for (const auto &entry : line->second)
          result.push_back(entry.first);
    }
    std::sort(result.begin(), result.end());
    result.erase(std::unique(result.begin(), result.end()), result.end());
    return result;
  }



  template <int dim>
  void
  ContactSurface<dim>::condense(std::vector<types::global_dof_index> &dofs,
                                FullMatrix<double>                   &matrix,
                                Vector<double> &vector) const
  {
    bool any = false;
    for (const auto d : dofs)
      any = any || constraint_lines.count(d) > 0;
    if (!any)
      return;
    const std::vector<types::global_dof_index> target = condensed_dofs(dofs);
    // C: local DoF i → condensed DoF j with weight C(i, j).
    FullMatrix<double> C(dofs.size(), target.size());
    const auto         column = [&](const types::global_dof_index d) {
      return std::lower_bound(target.begin(), target.end(), d) - target.begin();
    };
    for (unsigned int i = 0; i < dofs.size(); ++i)
    {
      const auto line = constraint_lines.find(dofs[i]);
      if (line == constraint_lines.end())
        C(i, column(dofs[i])) = 1.;
      else
        for (const auto &[parent, weight] : line->second)
          C(i, column(parent)) += weight;
    }
    Vector<double> condensed(target.size());
    C.Tvmult(condensed, vector);
    if (matrix.m() > 0)
    {
      FullMatrix<double> MC(dofs.size(), target.size()),
        CtMC(target.size(), target.size());
      matrix.mmult(MC, C);
      C.Tmmult(CtMC, MC);
      matrix = CtMC;
    }
    vector = condensed;
    dofs   = target;
  }



  template class ContactSurface<2>;
  template class ContactSurface<3>;
} // namespace sulcus
