#include <sulcus/base/input_error.h>
#include <sulcus/morph/surface_render.h>

#include <zlib.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <limits>

namespace sulcus
{
  namespace
  {
    /** Blue (lo) - white - red (hi), as the shape-index pictures use. */
    std::array<double, 3>
    diverging_colour(const double s)
    {
      const double                t = std::clamp(s, 0., 1.);
      const std::array<double, 3> blue{{0.23, 0.30, 0.75}},
        white{{0.87, 0.87, 0.87}}, red{{0.71, 0.02, 0.15}};
      const auto mix = [](const std::array<double, 3> &a,
                          const std::array<double, 3> &b,
                          const double                 u)
      {
        return std::array<double, 3>{{a[0] + u * (b[0] - a[0]),
                                      a[1] + u * (b[1] - a[1]),
                                      a[2] + u * (b[2] - a[2])}};
      };
      return t < 0.5 ? mix(blue, white, 2 * t) : mix(white, red, 2 * t - 1);
    }

    void
    put_u32(std::string &s, const unsigned int x)
    {
      for (int shift = 24; shift >= 0; shift -= 8)
        s += char((x >> shift) & 0xff);
    }

    void
    put_chunk(std::ofstream &out, const char *type, const std::string &data)
    {
      std::string chunk(type, 4);
      chunk += data;
      std::string length;
      put_u32(length, data.size());
      const unsigned int crc
        = crc32(0, reinterpret_cast<const Bytef *>(chunk.data()), chunk.size());
      std::string tail;
      put_u32(tail, crc);
      out << length << chunk << tail;
    }

    void
    write_png(const std::string                &filename,
              const unsigned int                width,
              const unsigned int                height,
              const std::vector<unsigned char> &rgb)
    {
      std::string raw;
      raw.reserve(height * (3 * width + 1));
      for (unsigned int y = 0; y < height; ++y)
      {
        raw += char(0); // no filter
        raw.append(reinterpret_cast<const char *>(&rgb[3 * width * y]),
                   3 * width);
      }
      uLongf      size = compressBound(raw.size());
      std::string packed(size, '\0');
      compress2(reinterpret_cast<Bytef *>(&packed[0]),
                &size,
                reinterpret_cast<const Bytef *>(raw.data()),
                raw.size(),
                6);
      packed.resize(size);

      std::ofstream out(filename, std::ios::binary);
      if (!out)
        throw InputError(filename, 0, "cannot write this file");
      out << "\x89PNG\r\n\x1a\n";
      std::string header;
      put_u32(header, width);
      put_u32(header, height);
      header += std::string("\x08\x02\x00\x00\x00", 5); // 8-bit RGB
      put_chunk(out, "IHDR", header);
      put_chunk(out, "IDAT", packed);
      put_chunk(out, "IEND", "");
    }
  } // namespace



  void
  render_surface_png(const TriangleMesh        &mesh,
                     const std::vector<double> &field,
                     const RenderOptions       &options,
                     const std::string         &filename)
  {
    // Screen axes (right, up) and the viewing direction for each view.
    const std::string &v    = options.view;
    const int          sign = (v.size() == 2 && v[0] == '-') ? -1 : 1;
    const char         axis = v.back();
    if (!(v.size() == 1 || (v.size() == 2 && v[0] == '-'))
        || (axis != 'x' && axis != 'y' && axis != 'z'))
      throw InputError("<command line>",
                       0,
                       "unknown view '" + v + "' (use x, -x, y, -y, z, -z)");
    const unsigned int depth_axis = axis - 'x';
    const unsigned int right_axis = (depth_axis + 1) % 3;
    const unsigned int up_axis    = (depth_axis + 2) % 3;

    const auto   box = mesh.bounding_box();
    const double extent
      = std::max(box.second[right_axis] - box.first[right_axis],
                 box.second[up_axis] - box.first[up_axis]);
    // A surface seen edge-on (zero extent) still gets a finite scale.
    const double pixel = 1.08 * (extent > 0 ? extent : 1.)
                         / std::min(options.width, options.height);
    const double cx = 0.5 * (box.first[right_axis] + box.second[right_axis]);
    const double cy = 0.5 * (box.first[up_axis] + box.second[up_axis]);
    const auto   screen = [&](const dealii::Point<3> &p)
    {
      // Looking along +axis, the right axis flips to keep a right-handed
      // picture.
      return std::array<double, 3>{
        {0.5 * options.width - sign * (p[right_axis] - cx) / pixel,
         0.5 * options.height - (p[up_axis] - cy) / pixel,
         sign * p[depth_axis]}};
    };

    const unsigned int         w = options.width, h = options.height;
    std::vector<double>        depth(w * h, std::numeric_limits<double>::max());
    std::vector<unsigned char> rgb(3 * w * h, 255);
    for (unsigned int f = 0; f < mesh.n_faces(); ++f)
    {
      const auto &t = mesh.face(f);
      const auto  a = screen(mesh.vertex(t[0])), b = screen(mesh.vertex(t[1])),
                 c = screen(mesh.vertex(t[2]));
      const double area
        = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
      if (area == 0)
        continue;
      auto n = mesh.face_area_normal(f);
      if (n.norm() == 0)
        continue;
      n /= n.norm();
      const double light = 0.25 + 0.75 * std::abs(n[depth_axis]);
      const int x0 = std::max(0, int(std::floor(std::min({a[0], b[0], c[0]}))));
      const int x1
        = std::min(int(w) - 1, int(std::ceil(std::max({a[0], b[0], c[0]}))));
      const int y0 = std::max(0, int(std::floor(std::min({a[1], b[1], c[1]}))));
      const int y1
        = std::min(int(h) - 1, int(std::ceil(std::max({a[1], b[1], c[1]}))));
      for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x)
        {
          const double px = x + 0.5, py = y + 0.5;
          const double l0
            = ((b[0] - px) * (c[1] - py) - (b[1] - py) * (c[0] - px)) / area;
          const double l1
            = ((c[0] - px) * (a[1] - py) - (c[1] - py) * (a[0] - px)) / area;
          const double l2 = 1 - l0 - l1;
          if (l0 < 0 || l1 < 0 || l2 < 0)
            continue;
          const double z = l0 * a[2] + l1 * b[2] + l2 * c[2];
          if (z >= depth[y * w + x])
            continue;
          depth[y * w + x] = z;
          const double s   = (l0 * field[t[0]] + l1 * field[t[1]]
                            + l2 * field[t[2]] - options.lo)
                           / (options.hi - options.lo);
          const auto colour = diverging_colour(s);
          for (unsigned int k = 0; k < 3; ++k)
            rgb[3 * (y * w + x) + k] = static_cast<unsigned char>(
              std::lround(255 * light * colour[k]));
        }
    }
    // Polylines on top, three pixels wide, sampled at half-pixel steps.
    for (const auto &line : options.polylines)
      for (std::size_t k = 0; k + 1 < line.size(); ++k)
      {
        const auto   a = screen(line[k]), b = screen(line[k + 1]);
        const double length = std::hypot(b[0] - a[0], b[1] - a[1]);
        const int    steps  = 1 + int(2 * length);
        for (int s = 0; s <= steps; ++s)
        {
          const double x = a[0] + (b[0] - a[0]) * s / steps,
                       y = a[1] + (b[1] - a[1]) * s / steps;
          for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx)
            {
              const int px = int(x) + dx, py = int(y) + dy;
              if (px >= 0 && py >= 0 && px < int(w) && py < int(h))
                for (unsigned int c = 0; c < 3; ++c)
                  rgb[3 * (py * w + px) + c] = 0;
            }
        }
      }
    write_png(filename, w, h, rgb);
  }
} // namespace sulcus
