// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MiniBayExport.h
 * @brief `minibay export SCENE.json --web DIR`: a scene's tiled world as OGC
 * 3D Tiles 1.1 for the web page (vtkMiniBayWebExporter, docs/web.md).
 */
#ifndef MiniBayExport_h
#define MiniBayExport_h

#include <string>
#include <vector>

namespace minibay
{
/// `minibay export`'s options.
struct ExportOptions
{
  std::string Scene;         ///< scene file with a `world` section
  std::string Web;           ///< the folder written (--web)
  int MaxZoom = 13;          ///< deepest zoom written (--max-zoom)
  std::vector<double> Box;   ///< west south east north, degrees (--box); empty: the whole world
  std::string Size = "1280x720"; ///< the page's size, WxH (--size)
  int MaxTiles = 4096;       ///< most tiles written (--max-tiles)
  int Threads = 0;           ///< tile threads (--threads; 0: all cores)
};

/**
 * Export and return a one-line summary (tiles, MiB, seconds). Throws
 * std::runtime_error with one line naming the file or option on failure:
 * no world, an unwritable or foreign folder, a MaxZoom outside [0, 16], a
 * bad box or size, more tiles than MaxTiles. Nothing is left behind then.
 */
std::string Export(const ExportOptions& options, std::vector<std::string>* warnings = nullptr);

/// Export() for the command line: 0, or 1 after "minibay: error: ..." on stderr; warnings and the summary (unless quiet) on stderr.
int RunExport(const ExportOptions& options, bool quiet);
}

#endif
