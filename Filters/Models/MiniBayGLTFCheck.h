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
 *   (optional in glTF, required by VTK) are errors;
 * - the sizes a hostile file would use to exhaust the stack or the memory
 *   (below, each with its reason): entries per collection, primitives,
 *   morph targets, node depth, drawn primitives, buffer sizes, node
 *   transforms, and the memory VTK's loader and the reader will allocate,
 *   estimated from the declared counts, against a budget;
 * - scenes list root nodes, each once (a node drawn twice, or a child
 *   drawn as a root without its parents' transforms, is a wrong picture).
 *
 * Errors are one line: the JSON path of the field and what is wrong.
 */
#ifndef MiniBayGLTFCheck_h
#define MiniBayGLTFCheck_h

#include <nlohmann/json.hpp>

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>

namespace minibay
{
/// Deepest array/object nesting accepted in a glTF (or scene) JSON text.
constexpr int MaxJSONDepth = 64;

/// Most values (numbers, strings, arrays, objects) in a glTF JSON text: a
/// parsed value takes about 64 bytes, and VTK's loader parses the text again.
constexpr std::size_t MaxJSONValues = 4000000;

/// Most entries of one top-level collection (nodes, meshes, accessors, ...),
/// and most animation samplers and channels in all: VTK's loader keeps a
/// structure of several hundred bytes for each (a million nodes exhaust it).
constexpr long long MaxGLTFEntries = 100000;

/// Most mesh primitives in all, and most drawn primitives (one output block
/// each, over every node of the drawn scene).
constexpr long long MaxGLTFPrimitives = 100000;

/// Most morph targets of one primitive (each a full copy of its attributes).
constexpr long long MaxMorphTargets = 64;

/// Deepest node hierarchy: VTK's loader composes transforms recursively, one
/// stack frame per level (a chain of 100,000 nodes overflows the stack).
constexpr int MaxNodeDepth = 256;

/// Largest buffer (byteLength, and an external buffer's file): 1 GiB.
constexpr long long MaxBufferBytes = 1LL << 30;

/// Largest .gltf or .glb file read: 1 GiB (it is read whole, and VTK's
/// loader reads it again).
constexpr std::uint64_t MaxModelFileBytes = std::uint64_t(1) << 30;

/// Largest external image file read: 256 MiB (as large as a decoded texture
/// may be).
constexpr std::uint64_t MaxImageFileBytes = std::uint64_t(256) << 20;

/// Most memory one model may take to load and draw: 4 GiB, or half the
/// memory the process may use (minibay::MemoryLimit()) when that is less,
/// so a model leaves room for the rest of the scene.
constexpr std::uint64_t MaxModelLoadBytes = std::uint64_t(4) << 30;

/// Largest vertex coordinate drawn, after the node transforms, in model
/// units (as MaxNodeTranslation).
constexpr double MaxModelCoordinate = 1e7;

/// Largest node translation (matrix or TRS), in model units: 1e7 (10,000 km
/// in meters); larger values overflow float precision in VTK's transforms.
constexpr double MaxNodeTranslation = 1e7;

/// Largest node scale factor (TRS scale, matrix 3x3 entries).
constexpr double MaxNodeScale = 1e6;

/// A URI for a message: quoted, control characters (a NUL) as '?', at most
/// 200 characters.
std::string QuoteURI(const std::string& uri);

/// Nesting depth of a JSON text's arrays and objects (strings skipped); stops
/// counting past `limit`, so a hostile text costs one linear scan.
int JSONNestingDepth(const char* text, std::size_t size, int limit);

/// An upper bound on the number of values in a JSON text (strings skipped);
/// stops counting past `limit`.
std::size_t JSONValueCount(const char* text, std::size_t size, std::size_t limit);

/**
 * An external resource's size: returns -1 with `error` set (one line, e.g.
 * "no such file", "is a FIFO, not a regular file") when it cannot be read.
 */
using GLTFResourceSize = std::function<long long(const std::string& uri, std::string& error)>;

/**
 * Validate a parsed glTF document. `binLength` is the .glb BIN chunk's length
 * (-1 without one); `externalSize` gives an external buffer's size.
 * `memoryBudget` bounds the bytes loading will allocate (buffers, decoded
 * accessors, cells, the drawn copies); the estimate is returned in
 * `loadBytes` when given. Returns false with `error` = "PATH: what".
 */
bool CheckGLTFDocument(const nlohmann::json& doc, long long binLength,
  const GLTFResourceSize& externalSize, std::uint64_t memoryBudget, std::string& error,
  std::uint64_t* loadBytes = nullptr);
}

#endif
