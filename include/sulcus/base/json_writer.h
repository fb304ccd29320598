#ifndef sulcus_base_json_writer_h
#define sulcus_base_json_writer_h

#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace sulcus
{
  /**
   * Builds one JSON object for the --json summaries that scripts read.
   * Values are numbers (written with 10 significant digits, non-finite ones
   * as null), strings, booleans, number arrays or nested objects; keys keep
   * the order in which they were added.
   */
  class JsonObject
  {
  public:
    JsonObject &
    add(const std::string &key, double value);

    JsonObject &
    add(const std::string &key, int value);

    JsonObject &
    add(const std::string &key, unsigned int value);

    JsonObject &
    add(const std::string &key, bool value);

    JsonObject &
    add(const std::string &key, const std::string &value);

    JsonObject &
    add(const std::string &key, const char *value);

    JsonObject &
    add(const std::string &key, const std::vector<double> &values);

    JsonObject &
    add(const std::string &key, const std::vector<std::string> &values);

    JsonObject &
    add(const std::string &key, const JsonObject &object);

    /** Appends the members of @p other (a flat union of two objects). */
    JsonObject &
    merge(const JsonObject &other);

    /** The object as one line of text. */
    std::string
    str() const;

  private:
    std::vector<std::pair<std::string, std::string>> members;
  };

  std::ostream &
  operator<<(std::ostream &out, const JsonObject &object);
} // namespace sulcus

#endif
