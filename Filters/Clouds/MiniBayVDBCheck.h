// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MiniBayVDBCheck.h
 * @brief A walk over an OpenVDB file's structure before OpenVDB reads it, no OpenVDB.
 *
 * OpenVDB 10's stream reader trusts the sizes a file declares: string and
 * metadata lengths, grid counts and compressed-chunk sizes are allocated or
 * read into fixed buffers as given (a negative zip/blosc chunk size is read
 * into the leaf's buffer before it is checked; a blosc header's sizes are
 * trusted; tile "active" flags are loaded as raw bools). This walk follows
 * the same layout OpenVDB's io::Stream reads (file format versions 222-224:
 * header, file metadata, then per grid its descriptor, compression flags,
 * metadata, transform, topology and leaf buffers) and checks every size
 * against the bytes that remain and against what the reader will allocate:
 *
 * - strings, metadata values, grid counts and node counts fit in the file;
 *   typed metadata have their type's size, bools are 0 or 1, delayed-load
 *   metadata is consistent with its blosc headers;
 * - grid types are trees of float, double, int32, int64 or 3-vectors with the
 *   standard 5-4-3 node layout (others, e.g. bool, mask or point grids, are
 *   refused by name), transforms are one of OpenVDB's map types;
 * - root tiles have a 0/1 active flag and distinct origins; every compressed
 *   value block has a known mask-compression code, and its zip or blosc
 *   chunk declares exactly the bytes the node needs, within the file;
 * - the sparse trees' memory (nodes and leaf buffers) is estimated, so the
 *   caller can refuse a file before OpenVDB allocates it.
 *
 * What remains OpenVDB's (and zlib's, blosc's): the contents of compressed
 * chunks are decompressed by them with the destination size bounded.
 */
#ifndef MiniBayVDBCheck_h
#define MiniBayVDBCheck_h

#include <cstddef>
#include <string>

namespace minibay
{
struct VDBFileSummary
{
  unsigned FileVersion = 0;
  int Grids = 0;
  double TreeBytes = 0.0; ///< estimated memory of every grid's tree once read
};

/**
 * Check a whole .vdb file held in memory. Returns false with `error` = one
 * line naming the byte offset and the field (without the file name).
 */
bool CheckVDBFile(const char* data, std::size_t size, VDBFileSummary& summary, std::string& error);
}

#endif
