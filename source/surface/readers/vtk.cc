// The reader of legacy VTK surfaces: ASCII POLYDATA or UNSTRUCTURED_GRID.

#include "reader_tools.h"

namespace sulcus
{
  namespace surface_readers
  {
    namespace
    {
      void
      read_vtk_points(Tokenizer &in, const Token &key, MeshBuilder &out)
      {
        if (out.n_vertices() > 0)
          fail(in.file, key.line, "more than one POINTS section");
        const std::size_t n    = in.count("the number of points");
        const Token       type = in.next_word();
        if (!std::isalpha(static_cast<unsigned char>(*type.begin)))
          fail(in.file,
               type.line,
               "expected the data type after 'POINTS n' (e.g. float), found "
                 + quoted(type));
        read_counted(in.file,
                     n,
                     "points",
                     [&](std::size_t)
                     {
                       const unsigned int line = in.line_of_next();
                       const double       x = in.number("a point coordinate");
                       const double       y = in.number("a point coordinate");
                       const double       z = in.number("a point coordinate");
                       out.add_vertex(x, y, z, line);
                     });
      }



      /**
       * The cells after "POLYGONS a b" or "CELLS a b": either the classic
       * records "n i0 ... i(n-1)" (a cells, b numbers in all) or, since file
       * version 5.1, "OFFSETS type" with a offsets and "CONNECTIVITY type"
       * with b indices.
       */
      CellArrays
      read_vtk_cells(Tokenizer &in, const Token &key)
      {
        const std::string keyword = key.str();
        const std::size_t a       = in.count("the number of cells");
        const std::size_t b       = in.count("the size of the cell list");
        CellArrays        c;

        if (in.peek().is("OFFSETS"))
        {
          in.next();
          in.next_word(); // the data type
          c.offsets.clear();
          read_counted(in.file,
                       a,
                       "offsets",
                       [&](std::size_t)
                       { c.offsets.push_back(in.integer("an offset")); });
          const Token t = in.next_word();
          if (!t.is("CONNECTIVITY"))
            fail(in.file,
                 t.line,
                 "expected CONNECTIVITY after the OFFSETS of " + keyword
                   + ", found " + quoted(t));
          in.next_word(); // the data type
          std::vector<unsigned int> lines;
          read_counted(in.file,
                       b,
                       "connectivity entries",
                       [&](std::size_t)
                       {
                         lines.push_back(in.line_of_next());
                         c.connectivity.push_back(in.integer("a point index"));
                       });
          if (c.offsets.empty())
            c.offsets.push_back(0);
          check_offsets(in.file, key.line, c);
          for (std::size_t k = 0; k < c.n_cells(); ++k)
          {
            const std::size_t first = c.offsets[k];
            c.lines.push_back(first < lines.size() ? lines[first] : key.line);
          }
        }
        else
        {
          read_counted(in.file,
                       a,
                       to_lower(keyword),
                       [&](std::size_t)
                       {
                         c.lines.push_back(in.line_of_next());
                         const std::size_t n
                           = in.count("the number of points of a cell");
                         for (std::size_t j = 0; j < n; ++j)
                           c.connectivity.push_back(
                             in.integer("a point index"));
                         c.offsets.push_back(
                           static_cast<long long>(c.connectivity.size()));
                       });
          if (a + c.connectivity.size() != b)
            fail(in.file,
                 key.line,
                 keyword + " gives the size " + std::to_string(b) + ", but its "
                   + std::to_string(a) + " records have "
                   + std::to_string(a + c.connectivity.size()) + " numbers");
        }
        return c;
      }



      /** Skip "FIELD name n" and its n arrays "name components tuples type
       * values". */
      void
      skip_vtk_field(Tokenizer &in)
      {
        in.next_word();
        const std::size_t n_arrays = in.count("the number of field arrays");
        for (std::size_t a = 0; a < n_arrays; ++a)
        {
          in.next_word();
          const std::size_t components = in.count("the number of components");
          const std::size_t tuples     = in.count("the number of tuples");
          in.next_word();
          for (std::size_t i = 0; i < components * tuples; ++i)
            in.next_word();
        }
      }
    } // namespace



    void
    read_vtk_grid(const std::string      &file,
                  const std::string      &text,
                  MeshBuilder            &out,
                  CellArrays             &cells,
                  std::vector<long long> &types,
                  bool                   &unstructured)
    {
      if (to_lower(text.substr(0, 14)) != "# vtk datafile")
        fail(file,
             1,
             "not a legacy VTK file: the first line must be '# vtk DataFile "
             "Version x.x'");
      Tokenizer in(file, text.data(), text.data() + text.size());
      in.skip_line(); // version
      in.skip_line(); // title

      const Token encoding = in.next_word();
      if (encoding.is("BINARY"))
        fail(file,
             encoding.line,
             "binary legacy VTK is not supported; write ASCII");
      if (!encoding.is("ASCII"))
        fail(file,
             encoding.line,
             "expected ASCII or BINARY on line 3, found " + quoted(encoding));
      const Token dataset_key = in.next_word();
      if (!dataset_key.is("DATASET"))
        fail(file,
             dataset_key.line,
             "expected DATASET, found " + quoted(dataset_key));
      const Token dataset = in.next_word();
      unstructured        = dataset.is("UNSTRUCTURED_GRID");
      if (!unstructured && !dataset.is("POLYDATA"))
        fail(file,
             dataset.line,
             "DATASET " + dataset.str()
               + " is not supported (use POLYDATA or UNSTRUCTURED_GRID)");
      const char *const cells_key = unstructured ? "CELLS" : "POLYGONS";

      unsigned int cells_line = 0;
      unsigned int types_line = 0;
      for (Token key = in.next(); !key.empty(); key = in.next())
      {
        if (key.is("POINTS"))
          read_vtk_points(in, key, out);
        else if (key.is(cells_key))
        {
          cells      = read_vtk_cells(in, key);
          cells_line = key.line;
        }
        else if (!unstructured && (key.is("VERTICES") || key.is("LINES")))
          read_vtk_cells(in, key);
        else if (!unstructured && key.is("TRIANGLE_STRIPS"))
          fail(file,
               key.line,
               "TRIANGLE_STRIPS are not supported; write POLYGONS");
        else if (unstructured && key.is("CELL_TYPES"))
        {
          types_line          = key.line;
          const std::size_t n = in.count("the number of cell types");
          types.clear();
          read_counted(file,
                       n,
                       "cell types",
                       [&](std::size_t)
                       { types.push_back(in.integer("a cell type")); });
        }
        else if (key.is("FIELD"))
          skip_vtk_field(in);
        else if (key.is("METADATA"))
          in.skip_block();
        else if (key.is("POINT_DATA") || key.is("CELL_DATA"))
          break; // data on the geometry, not needed
        else
          fail(file,
               key.line,
               "unexpected " + quoted(key) + " in a legacy VTK " + dataset.str()
                 + " file");
      }

      if (unstructured && cells.n_cells() > 0)
      {
        if (types_line == 0)
          fail(file, cells_line, "CELLS without CELL_TYPES");
        if (types.size() != cells.n_cells())
          fail(file,
               types_line,
               "CELL_TYPES has " + std::to_string(types.size())
                 + " entries, but CELLS has " + std::to_string(cells.n_cells())
                 + " cells");
      }
    }



    SurfaceMesh
    read_vtk(const std::string &file, const std::string &text)
    {
      MeshBuilder            out(file, "cell");
      CellArrays             cells;
      std::vector<long long> types;
      bool                   unstructured = false;
      read_vtk_grid(file, text, out, cells, types, unstructured);
      if (!unstructured)
        out.face_name = "polygon";
      add_cells(out, cells, unstructured ? &types : nullptr);
      return out.finish();
    }



    TetMesh
    read_vtk_tets(const std::string &file, const std::string &text)
    {
      MeshBuilder            out(file, "tetrahedron");
      CellArrays             cells;
      std::vector<long long> types;
      bool                   unstructured = false;
      read_vtk_grid(file, text, out, cells, types, unstructured);
      if (unstructured)
        add_tetrahedra(out, cells, types);
      return out.finish_tetrahedra();
    }
  } // namespace surface_readers
} // namespace sulcus
