// Internal to the mesh readers: the little XML that VTU and GIfTI files
// need (start tags with attributes, element text), base64 and zlib/gzip
// decoding of their binary arrays.

#ifndef sulcus_surface_readers_xml_tools_h
#define sulcus_surface_readers_xml_tools_h

#include <cstddef>
#include <map>
#include <string>

namespace sulcus
{
  namespace surface_readers
  {
    /** The line (from 1) of byte @p position of @p text. */
    unsigned int
    line_of(const std::string &text, std::size_t position);

    /**
     * An XML start tag: where it begins and its content starts, whether it
     * closes itself, its attributes. No namespaces, entities or CDATA: as
     * much XML as VTK and GIfTI writers produce.
     */
    struct XmlTag
    {
      std::size_t                        begin   = std::string::npos; ///< '<'
      std::size_t                        content = 0; ///< after '>'
      bool                               self_closing = false;
      std::map<std::string, std::string> attributes;

      bool
      found() const
      {
        return begin != std::string::npos;
      }

      std::string
      attribute(const std::string &name, const std::string &fallback = "") const
      {
        const auto a = attributes.find(name);
        return a == attributes.end() ? fallback : a->second;
      }
    };

    /**
     * The first tag <@p name ...> in [@p from, @p to), not found if none;
     * a malformed tag is an InputError naming its line.
     */
    XmlTag
    find_tag(const std::string &file,
             const std::string &text,
             const std::string &name,
             std::size_t        from,
             std::size_t        to = std::string::npos);

    /**
     * The attribute @p name of @p tag as a non-negative integer; otherwise
     * an InputError "WHAT needs a non-negative integer NAME, found '...'"
     * at the tag's line (@p what names the element in the message).
     */
    std::size_t
    count_attribute(const std::string &file,
                    const std::string &text,
                    const XmlTag      &tag,
                    const std::string &name,
                    const std::string &what);

    /**
     * Where the element opened by @p tag ends: the position of its
     * </@p name>, or its content position if it closes itself. A missing
     * end tag is an InputError.
     */
    std::size_t
    element_end(const std::string &file,
                const std::string &text,
                const std::string &name,
                const XmlTag      &tag);

    /**
     * Decode base64, skipping whitespace. Padding ('=') ends a stream and
     * the next character starts a new one: VTK writes the header of a
     * binary DataArray and its data as separate base64 streams one after
     * the other (deal.II and ParaView do), or as one; read this way, both
     * give the same bytes. Returns false on a character that is not base64.
     */
    bool
    decode_base64(const char *begin, const char *end, std::string &bytes);

    /**
     * Inflate @p compressed, a zlib or a gzip stream (told by its header),
     * into exactly @p size bytes. Returns false if it does not decompress
     * or decompresses to another size.
     */
    bool
    inflate_exactly(const std::string &compressed,
                    std::size_t        size,
                    std::string       &bytes);
  } // namespace surface_readers
} // namespace sulcus

#endif
