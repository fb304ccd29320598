// Internal to the mesh import (mesh_import.cc, mesh_import_parameters.cc
// and cortex_layers.cc): how its messages name parameters and numbers.

#ifndef sulcus_geometry_mesh_import_tools_h
#define sulcus_geometry_mesh_import_tools_h

#include <sstream>
#include <string>

namespace sulcus
{
  namespace mesh_import_tools
  {
    /** The path of entry @p entry of the imported brain scene's subsection. */
    inline std::string
    path(const std::string &entry)
    {
      return "Scene/Mesh/" + entry;
    }

    /** @p x with @p digits significant digits, for messages. */
    inline std::string
    format(const double x, const int digits = 4)
    {
      std::ostringstream s;
      s.precision(digits);
      s << x;
      return s.str();
    }
  } // namespace mesh_import_tools
} // namespace sulcus

#endif
