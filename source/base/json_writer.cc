#include <sulcus/base/json_writer.h>

#include <cmath>
#include <cstdio>

namespace sulcus
{
  namespace
  {
    std::string
    number(const double x)
    {
      if (!std::isfinite(x))
        return "null";
      char buffer[32];
      std::snprintf(buffer, sizeof(buffer), "%.10g", x);
      return buffer;
    }

    std::string
    quoted(const std::string &s)
    {
      std::string q = "\"";
      for (const char c : s)
        switch (c)
        {
          case '"':
            q += "\\\"";
            break;
          case '\\':
            q += "\\\\";
            break;
          case '\n':
            q += "\\n";
            break;
          case '\t':
            q += "\\t";
            break;
          default:
            if (static_cast<unsigned char>(c) < 0x20)
            {
              char buffer[8];
              std::snprintf(buffer, sizeof(buffer), "\\u%04x", c);
              q += buffer;
            }
            else
              q += c;
        }
      return q + "\"";
    }
  } // namespace



  JsonObject &
  JsonObject::add(const std::string &key, const double value)
  {
    members.emplace_back(key, number(value));
    return *this;
  }



  JsonObject &
  JsonObject::add(const std::string &key, const int value)
  {
    members.emplace_back(key, std::to_string(value));
    return *this;
  }



  JsonObject &
  JsonObject::add(const std::string &key, const unsigned int value)
  {
    members.emplace_back(key, std::to_string(value));
    return *this;
  }



  JsonObject &
  JsonObject::add(const std::string &key, const bool value)
  {
    members.emplace_back(key, value ? "true" : "false");
    return *this;
  }



  JsonObject &
  JsonObject::add(const std::string &key, const std::string &value)
  {
    members.emplace_back(key, quoted(value));
    return *this;
  }



  JsonObject &
  JsonObject::add(const std::string &key, const char *value)
  {
    return add(key, std::string(value));
  }



  JsonObject &
  JsonObject::add(const std::string &key, const std::vector<double> &values)
  {
    std::string s = "[";
    for (std::size_t i = 0; i < values.size(); ++i)
      s += (i ? "," : "") + number(values[i]);
    members.emplace_back(key, s + "]");
    return *this;
  }



  JsonObject &
  JsonObject::add(const std::string              &key,
                  const std::vector<std::string> &values)
  {
    std::string s = "[";
    for (std::size_t i = 0; i < values.size(); ++i)
      s += (i ? "," : "") + quoted(values[i]);
    members.emplace_back(key, s + "]");
    return *this;
  }



  JsonObject &
  JsonObject::add(const std::string &key, const JsonObject &object)
  {
    members.emplace_back(key, object.str());
    return *this;
  }



  JsonObject &
  JsonObject::merge(const JsonObject &other)
  {
    members.insert(members.end(), other.members.begin(), other.members.end());
    return *this;
  }



  std::string
  JsonObject::str() const
  {
    std::string s = "{";
    for (std::size_t i = 0; i < members.size(); ++i)
      s += (i ? "," : "") + quoted(members[i].first) + ":" + members[i].second;
    return s + "}";
  }



  std::ostream &
  operator<<(std::ostream &out, const JsonObject &object)
  {
    return out << object.str();
  }
} // namespace sulcus
