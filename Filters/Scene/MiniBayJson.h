// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MiniBayJson.h
 * @brief Strict scene-file field access: every error names the file and field.
 */
#ifndef MiniBayJson_h
#define MiniBayJson_h

#include <MiniBayParameter.h> // For minibay::Parameter
#include <nlohmann/json.hpp>

#include <initializer_list>
#include <limits>
#include <stdexcept>
#include <string>

namespace minibay
{
/// An error in a scene (or its use), already formatted as one line.
class SceneError : public std::runtime_error
{
public:
  explicit SceneError(const std::string& what)
    : std::runtime_error(what)
  {
  }
};

/**
 * Reads typed fields out of a scene file's JSON. Every accessor throws
 * SceneError("FILE: PATH: what is wrong") on a wrong type, a value out of
 * range, or (CheckKeys) an unknown key.
 */
class JsonReader
{
public:
  using json = nlohmann::json;
  explicit JsonReader(std::string file)
    : File(std::move(file))
  {
  }

  /// Parse a whole file; syntax errors name the line and column.
  json ParseFile() const;

  [[noreturn]] void Fail(const std::string& path, const std::string& what) const;

  /// Longest key path and message echoed in an error, in bytes.
  static constexpr std::size_t MaxKeyEcho = 200;
  static constexpr std::size_t MaxMessage = 2000;
  /// text as one printable line (control bytes as '?'), cut after maxLength bytes.
  static std::string Printable(const std::string& text, std::size_t maxLength = 4096);

  void RequireObject(const json& v, const std::string& path) const;
  void CheckKeys(const json& obj, const std::string& path,
    std::initializer_list<const char*> allowed) const;

  double Number(const json& obj, const char* key, const std::string& path, double def,
    double lo = -std::numeric_limits<double>::infinity(),
    double hi = std::numeric_limits<double>::infinity()) const;
  double RequiredNumber(const json& obj, const char* key, const std::string& path,
    double lo = -std::numeric_limits<double>::infinity(),
    double hi = std::numeric_limits<double>::infinity()) const;
  int Integer(const json& obj, const char* key, const std::string& path, int def, int lo,
    int hi) const;
  /**
   * A table's parameter (MiniBayParameter.h) at `path`.`p.Key`: within
   * [p.Min, p.Max] and, when p.Positive, > 0 ("must be > 0"); `def` without
   * the key. The table is the one fact; the error names the field.
   */
  double Number(const json& obj, const std::string& path, const Parameter& p, double def) const;
  /// As Number, for an Integer parameter: an integer within [p.IntMin(), p.IntMax()].
  int Integer(const json& obj, const std::string& path, const Parameter& p, int def) const;
  bool Bool(const json& obj, const char* key, const std::string& path, bool def) const;
  std::string String(const json& obj, const char* key, const std::string& path,
    const std::string& def) const;
  /// [r, g, b] in [0, 1].
  void Color(const json& obj, const char* key, const std::string& path, double rgb[3]) const;
  /// An array of exactly n numbers.
  void Vector(const json& obj, const char* key, const std::string& path, double* out,
    int n) const;
  /// {"lon": .., "lat": .., "alt": ..}; alt defaults to 0; lat within Web Mercator.
  void LonLatAlt(const json& obj, const char* key, const std::string& path, double lla[3],
    bool required = true) const;

  static std::string Join(const std::string& path, const std::string& key)
  {
    return path.empty() ? key : path + "." + key;
  }
  static std::string Index(const std::string& path, size_t i)
  {
    return path + "[" + std::to_string(i) + "]";
  }

  const std::string& GetFile() const { return this->File; }

private:
  std::string File;
};
}

#endif
