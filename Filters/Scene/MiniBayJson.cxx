// SPDX-License-Identifier: BSD-3-Clause
#include "MiniBayJson.h"

#include "MiniBayGLTFCheck.h" // JSONNestingDepth
#include <MiniBayInputFile.h>
#include <MiniBayMessage.h>
#include <MiniBayMercator.h>

#include <algorithm>

#include <cmath>
#include <fstream>
#include <sstream>

namespace minibay
{
namespace
{
std::string TypeName(const nlohmann::json& v)
{
  return v.type_name();
}
}

nlohmann::json JsonReader::ParseFile() const
{
  // A regular file of at most TextFileLimit: never a FIFO, a device, or a
  // file read until memory runs out.
  std::string text, error;
  if (!ReadInputFile(this->File, TextFileLimit, text, error))
  {
    throw SceneError(Printable(this->File) + ": cannot open scene file (" + error + ")");
  }
  // Bounded nesting: nothing in a scene is deeper than a few levels, and
  // deep values would make printing them (in error messages) recurse.
  if (JSONNestingDepth(text.data(), text.size(), MaxJSONDepth) > MaxJSONDepth)
  {
    throw SceneError(this->File + ": JSON nested deeper than " + std::to_string(MaxJSONDepth) +
      " levels");
  }
  try
  {
    return json::parse(text);
  }
  catch (const json::parse_error& e)
  {
    // Turn the byte offset into a line and column.
    size_t line = 1, col = 1;
    for (size_t i = 0; i + 1 < e.byte && i < text.size(); ++i)
    {
      if (text[i] == '\n')
      {
        ++line;
        col = 1;
      }
      else
      {
        ++col;
      }
    }
    // nlohmann's text: "[json.exception...] parse error at line 1, column 2:
    // syntax error while parsing value - invalid literal; last read: '<bytes>'".
    // Kept: the reason in words; dropped: the id and the raw bytes.
    std::string msg = e.what();
    const auto pos = msg.find("syntax error");
    if (pos != std::string::npos)
    {
      msg = msg.substr(pos);
    }
    const auto last = msg.find("; last read");
    if (last != std::string::npos)
    {
      msg = msg.substr(0, last);
    }
    throw SceneError(this->File + ":" + std::to_string(line) + ":" + std::to_string(col) +
      ": JSON " + msg);
  }
  catch (const json::exception& e)
  {
    // e.g. a number too large for a double (1e999).
    std::string msg = e.what();
    const auto pos = msg.find("] ");
    throw SceneError(this->File + ": JSON " + (pos == std::string::npos ? msg : msg.substr(pos + 2)));
  }
}

void JsonReader::Fail(const std::string& path, const std::string& what) const
{
  throw SceneError(Printable(this->File) + ": " +
    (path.empty() ? std::string("(top level)") : Printable(path, MaxKeyEcho)) + ": " +
    Printable(what, MaxMessage));
}

std::string JsonReader::Printable(const std::string& text, std::size_t maxLength)
{
  return PrintableLine(text, maxLength);
}

void JsonReader::RequireObject(const json& v, const std::string& path) const
{
  if (!v.is_object())
  {
    this->Fail(path, "expected an object, got " + TypeName(v));
  }
}

void JsonReader::CheckKeys(
  const json& obj, const std::string& path, std::initializer_list<const char*> allowed) const
{
  this->RequireObject(obj, path);
  for (auto it = obj.begin(); it != obj.end(); ++it)
  {
    bool known = false;
    for (const char* a : allowed)
    {
      known = known || it.key() == a;
    }
    if (!known)
    {
      std::string list;
      for (const char* a : allowed)
      {
        list += list.empty() ? a : std::string(", ") + a;
      }
      this->Fail(Join(path, it.key()), "unknown key (expected one of: " + list + ")");
    }
  }
}

double JsonReader::Number(const json& obj, const char* key, const std::string& path, double def,
  double lo, double hi) const
{
  if (!obj.contains(key))
  {
    return def;
  }
  return this->RequiredNumber(obj, key, path, lo, hi);
}

double JsonReader::RequiredNumber(
  const json& obj, const char* key, const std::string& path, double lo, double hi) const
{
  const std::string p = Join(path, key);
  if (!obj.contains(key))
  {
    this->Fail(p, "missing (a number is required)");
  }
  const json& v = obj.at(key);
  if (!v.is_number())
  {
    this->Fail(p, "expected a number, got " + TypeName(v));
  }
  const double d = v.get<double>();
  if (!std::isfinite(d) || d < lo || d > hi)
  {
    std::ostringstream s;
    s << d << " is outside [" << lo << ", " << hi << "]";
    this->Fail(p, s.str());
  }
  return d;
}

int JsonReader::Integer(
  const json& obj, const char* key, const std::string& path, int def, int lo, int hi) const
{
  if (!obj.contains(key))
  {
    return def;
  }
  const std::string p = Join(path, key);
  const json& v = obj.at(key);
  if (!v.is_number_integer())
  {
    this->Fail(p, "expected an integer, got " + TypeName(v));
  }
  const long long i = v.get<long long>();
  if (i < lo || i > hi)
  {
    this->Fail(p,
      std::to_string(i) + " is outside [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  }
  return static_cast<int>(i);
}

double JsonReader::Number(
  const json& obj, const std::string& path, const Parameter& p, double def) const
{
  const double value = this->Number(obj, p.Key, path, def, p.Min, p.Max);
  if (p.Positive && !(value > 0.0))
  {
    this->Fail(Join(path, p.Key), "must be > 0");
  }
  return value;
}

int JsonReader::Integer(const json& obj, const std::string& path, const Parameter& p, int def) const
{
  return this->Integer(obj, p.Key, path, def, p.IntMin(), p.IntMax());
}

bool JsonReader::Bool(const json& obj, const char* key, const std::string& path, bool def) const
{
  if (!obj.contains(key))
  {
    return def;
  }
  const json& v = obj.at(key);
  if (!v.is_boolean())
  {
    this->Fail(Join(path, key), "expected true or false, got " + TypeName(v));
  }
  return v.get<bool>();
}

std::string JsonReader::String(
  const json& obj, const char* key, const std::string& path, const std::string& def) const
{
  if (!obj.contains(key))
  {
    return def;
  }
  const json& v = obj.at(key);
  if (!v.is_string())
  {
    this->Fail(Join(path, key), "expected a string, got " + TypeName(v));
  }
  std::string s = v.get<std::string>();
  if (s.find('\0') != std::string::npos)
  {
    // "a\u0000b" would name file "a" to every C API.
    this->Fail(Join(path, key), "holds a NUL character (\\u0000)");
  }
  return s;
}

void JsonReader::Vector(
  const json& obj, const char* key, const std::string& path, double* out, int n) const
{
  const std::string p = Join(path, key);
  const json& v = obj.at(key);
  if (!v.is_array() || static_cast<int>(v.size()) != n)
  {
    this->Fail(p, "expected an array of " + std::to_string(n) + " numbers, got " + TypeName(v));
  }
  for (int i = 0; i < n; ++i)
  {
    if (!v[i].is_number() || !std::isfinite(v[i].get<double>()))
    {
      this->Fail(Index(p, i), "expected a finite number, got " + TypeName(v[i]));
    }
    out[i] = v[i].get<double>();
  }
}

void JsonReader::Color(const json& obj, const char* key, const std::string& path, double rgb[3]) const
{
  if (!obj.contains(key))
  {
    return;
  }
  double c[3];
  this->Vector(obj, key, path, c, 3);
  for (int i = 0; i < 3; ++i)
  {
    if (c[i] < 0.0 || c[i] > 1.0)
    {
      this->Fail(Index(Join(path, key), i), "color components must lie in [0, 1]");
    }
    rgb[i] = c[i];
  }
}

void JsonReader::LonLatAlt(
  const json& obj, const char* key, const std::string& path, double lla[3], bool required) const
{
  const std::string p = Join(path, key);
  if (!obj.contains(key))
  {
    if (required)
    {
      this->Fail(p, "missing (expected {\"lon\": .., \"lat\": .., \"alt\": ..})");
    }
    return;
  }
  const json& v = obj.at(key);
  this->CheckKeys(v, p, { "lon", "lat", "alt" });
  lla[0] = this->RequiredNumber(v, "lon", p, -180.0, 180.0);
  lla[1] = this->RequiredNumber(v, "lat", p, -90.0, 90.0);
  if (std::abs(lla[1]) > mercator::MaxLatitude)
  {
    this->Fail(Join(p, "lat"), "latitude " + std::to_string(lla[1]) +
        " is beyond Web Mercator's +/-" + mercator::MaxLatitudeText() + " degrees");
  }
  lla[2] = this->Number(v, "alt", p, 0.0);
}
}
