// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MiniBayGLTFCheck.h
 * @brief Validation of a glTF 2.0 document before VTK's loader sees it, no VTK.
 *
 * VTK's vtkGLTFDocumentLoader trusts the file: it indexes accessors, buffer
 * views and nodes as declared, reads past buffers, recurses through nested
 * JSON and looks up required keys without checking them (an assertion inside
 * its JSON library). These checks are what it leaves out, against the glTF
 * 2.0 specification:
 *
 * - nesting depth of the JSON text at most MaxJSONDepth;
 * - every top-level collection an array of objects, every index an integer
 *   inside its collection, required keys present with their types
 *   (accessor componentType/count/type, bufferView buffer/byteLength, buffer
 *   byteLength, animation channel target/path, sampler input/output, camera
 *   type and its projection, light type);
 * - buffers hold what they declare (the .glb BIN chunk, a base64 data URI's
 *   decoded length, an external file's size); buffer views lie in their
 *   buffer; accessors (and sparse indices/values) lie in their buffer view
 *   with its stride; a primitive's attributes share one count and have the
 *   types the specification allows;
 * - nodes form a forest (no node with two parents, no cycle);
 * - nothing VTK's loader would silently drop (which shifts every later index
 *   of its collection) or look up unchecked: buffer view targets other than
 *   34962/34963, image types other than PNG/JPEG, empty scenes and textures,
 *   skinned nodes with a matrix, and materials without pbrMetallicRoughness
 *   (optional in glTF, required by VTK) are errors.
 *
 * Errors are one line: the JSON path of the field and what is wrong.
 */
#ifndef MiniBayGLTFCheck_h
#define MiniBayGLTFCheck_h

#include <nlohmann/json.hpp>

#include <cstddef>
#include <functional>
#include <string>

namespace minibay
{
/// Deepest array/object nesting accepted in a glTF (or scene) JSON text.
constexpr int MaxJSONDepth = 64;

/// Nesting depth of a JSON text's arrays and objects (strings skipped); stops
/// counting past `limit`, so a hostile text costs one linear scan.
int JSONNestingDepth(const char* text, std::size_t size, int limit);

/**
 * Validate a parsed glTF document. `binLength` is the .glb BIN chunk's length
 * (-1 without one); `externalSize(uri)` gives an external buffer's size in
 * bytes (-1 if missing). Returns false with `error` = "PATH: what".
 */
bool CheckGLTFDocument(const nlohmann::json& doc, long long binLength,
  const std::function<long long(const std::string& uri)>& externalSize, std::string& error);
}

#endif
