// SPDX-License-Identifier: BSD-3-Clause
// minibay: render MiniBay scene files from the command line.
#include "MiniBayBake.h"
#include "MiniBayClock.h"
#include "MiniBayCloudsSection.h"
#include "MiniBayDisplay.h"
#include "MiniBayExport.h"
#include "MiniBayImageOutput.h"
#include "MiniBayScene.h"
#include "MiniBayViewer.h"
#include "MiniBayWorldSection.h"

#include <CLI/CLI.hpp>

#include <vtkLogger.h>
#include <vtkObject.h>
#include <vtkNew.h>
#include <vtkOutputWindow.h>
#include <vtkStringOutputWindow.h>

#include <MiniBayInputFile.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <iostream>
#include <new>
#include <regex>
#include <string>
#include <unistd.h>

namespace
{
bool ParseSize(const std::string& text, int& w, int& h)
{
  std::smatch m;
  static const std::regex re("^([0-9]{1,5})x([0-9]{1,5})$");
  if (!std::regex_match(text, m, re))
  {
    return false;
  }
  w = std::stoi(m[1]);
  h = std::stoi(m[2]);
  return w > 0 && h > 0;
}

void Progress(int done, int total, bool quiet)
{
  if (quiet)
  {
    return;
  }
  const int width = 30;
  const int filled = total > 0 ? done * width / total : width;
  std::fprintf(stderr, "\r[%.*s%*s] %d/%d frames", filled, "##############################",
    width - filled, "", done, total);
  if (done == total)
  {
    std::fprintf(stderr, "\n");
  }
  std::fflush(stderr);
}


/// Keep VTK's own reports off stderr: its output window (ERR| blocks and
/// executive dumps) and its logger (coloured WARN| lines). Errors still
/// reach the user, as one SceneError line each.
void Quiet(vtkOutputWindow* window)
{
  vtkOutputWindow::SetInstance(window);
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
}

/// --size against what a frame needs (Scene::CheckImageSize), as a usage error.
void CheckSize(int w, int h)
{
  try
  {
    minibay::Scene::CheckImageSize(w, h);
  }
  catch (const minibay::SceneError& e)
  {
    throw minibay::SceneError(std::string("--size: ") + e.what());
  }
}

/// The scene time --time gives: seconds or HH:MM:SS, within the scene-time range.
double ParseTime(const std::string& text)
{
  double time = 0.0;
  if (!minibay::ParseClockTime(text, time, minibay::SceneClockFormat()))
  {
    char* end = nullptr;
    time = std::strtod(text.c_str(), &end);
    if (text.empty() || !end || *end != '\0')
    {
      throw minibay::SceneError("--time: expected seconds or HH:MM:SS, got '" +
        minibay::JsonReader::Printable(text, minibay::JsonReader::MaxKeyEcho) + "'");
    }
  }
  std::string error;
  if (!minibay::CheckSceneTime(time, error))
  {
    throw minibay::SceneError("--time: " + error);
  }
  return time;
}

/// An exception that is not a SceneError (a library's, escaped from a
/// reader): still one line naming the file, never a bare library message.
int ReportUnexpected(const std::string& file, const std::exception& e)
{
  if (dynamic_cast<const std::bad_alloc*>(&e))
  {
    std::cerr << "minibay: error: " << file << ": out of memory\n";
  }
  else
  {
    std::cerr << "minibay: error: " << file << ": " << e.what() << "\n";
  }
  return 1;
}

/// `minibay bake`: the clouds of a scene file, or one cloud from options, to a .vdb.
CLI::App* AddBakeCommand(CLI::App& app, minibay::BakeOptions& o, bool& quiet)
{
  CLI::App* bake = app.add_subcommand("bake",
    "Bake the clouds of a scene file (or one cloud given by options) to an OpenVDB file");
  bake->add_option("scene", o.Scene, "Scene file with a 'clouds' section");
  bake->add_option("-o,--output", o.Output, "Output .vdb")->capture_default_str();
  bake->add_option("--time", o.Time, "Scene time in seconds (default: the scene's time.start)")
    ->each([&o](const std::string&) { o.TimeGiven = true; });
  auto* one = bake->add_option_group("single cloud", "One cloud, without a scene file");
  one->add_option("--lon", o.Lon, "Cloud center longitude, degrees");
  one->add_option("--lat", o.Lat, "Cloud center latitude, degrees");
  one->add_option("--alt", o.Alt, "Cloud center altitude, meters")->capture_default_str();
  one->add_option("--radius", o.Radius, "Radius, meters")->capture_default_str();
  one->add_option("--voxel-size", o.VoxelSize, "Voxel size, meters")->capture_default_str();
  one->add_option("--octaves", o.Octaves, "Noise octaves, 1-12")->capture_default_str();
  one->add_option("--persistence", o.Persistence, "Amplitude ratio between octaves")->capture_default_str();
  one->add_option("--lacunarity", o.Lacunarity, "Frequency ratio between octaves")->capture_default_str();
  one->add_option("--frequency", o.Frequency, "Noise cycles per meter")->capture_default_str();
  one->add_option("--noise-strength", o.NoiseStrength, "Noise amplitude, in radii")->capture_default_str();
  one->add_option("--falloff-start", o.FalloffStart, "Soft edge start, in radii")->capture_default_str();
  one->add_option("--falloff-end", o.FalloffEnd, "Soft edge end (zero density), in radii")->capture_default_str();
  one->add_option("--density-scale", o.DensityScale, "Density multiplier")->capture_default_str();
  one->add_option("--wind-speed", o.WindSpeed, "Noise units per second along the wind")->capture_default_str();
  one->add_option("--seed", o.Seed, "Noise seed")->capture_default_str();
  one->add_option("--origin", o.Origin, "Scene origin lon lat alt (default: the standard origin)")
    ->expected(3);
  bake->add_option("--memory-budget", o.MemoryBudget, "Largest dense grid, MiB")->capture_default_str();
  const minibay::Parameter& threads = minibay::CloudSourceParameters::NumberOfThreads;
  bake->add_option("--threads", o.Threads, "Bake threads (0: all cores)")
    ->check(CLI::Range(threads.IntMin(), threads.IntMax()));
  bake->add_flag("-q,--quiet", quiet, "No summary line");
  return bake;
}

/// `minibay export`: a scene's tiled world as 3D Tiles 1.1 for the web page (docs/web.md).
CLI::App* AddExportCommand(CLI::App& app, minibay::ExportOptions& o, bool& quiet)
{
  CLI::App* cmd = app.add_subcommand("export",
    "Export a scene's tiled world as OGC 3D Tiles 1.1 and the web page's scene (docs/web.md)");
  cmd->add_option("scene", o.Scene, "Scene file with a 'world' section")->required();
  cmd->add_option("--web", o.Web, "Output folder (tileset.json, tiles/, scene.json)")->required();
  cmd->add_option("--max-zoom", o.MaxZoom, "Deepest zoom written")->check(CLI::Range(0, 16))
    ->capture_default_str();
  cmd->add_option("--box", o.Box, "west south east north, degrees (default: the whole world)")->expected(4);
  cmd->add_option("--size", o.Size, "The page's size WxH")->capture_default_str();
  cmd->add_option("--max-tiles", o.MaxTiles, "Most tiles written")->capture_default_str();
  cmd->add_option("--threads", o.Threads, "Tile threads (0: all cores)")->check(CLI::Range(0, 64));
  cmd->add_flag("-q,--quiet", quiet, "No summary line");
  return cmd;
}

/// `minibay view` options.
struct ViewOptions
{
  std::string Scene, Size = "1280x720", DemDir, Screenshot = "minibay-view.png", Events;
  std::string Drift = "move";
  int Reduction = 4;
  double Time = 0.0;
  bool TimeGiven = false, Play = false, Verbose = false, NoLod = false;
};

CLI::App* AddViewCommand(CLI::App& app, ViewOptions& o)
{
  CLI::App* view = app.add_subcommand("view",
    "Open an interactive window on a scene file (fly, play the clock, switch styles; "
    "press h for the keys, see docs/interactive.md)");
  view->add_option("scene", o.Scene, "Scene file (JSON, see docs/scene-format.md)")->required();
  view->add_option("--size", o.Size, "Window size WxH")->capture_default_str();
  view->add_option("--dem-dir", o.DemDir, "Folder holding the USGS DEMs");
  view->add_option("--time", o.Time, "Scene time at start, seconds (default: time.start)")
    ->each([&o](const std::string&) { o.TimeGiven = true; });
  view->add_flag("--play", o.Play, "Start with the clock running");
  view->add_option("--screenshot", o.Screenshot, "Screenshot name for P (numbered _0000, _0001, ...)")
    ->capture_default_str();
  view->add_option("--events", o.Events,
    "Play a recorded event file (vtkInteractorEventRecorder format), then exit");
  view->add_option("--drift", o.Drift,
      "Cloud drift: move (the baked grid travels with the wind) or rebake (bake every frame, as render does)")
    ->check(CLI::IsMember({ "move", "rebake" }))
    ->capture_default_str();
  view->add_option("--reduction", o.Reduction,
      "Cloud resolution divisor while the camera or clock moves (1: full resolution)")
    ->check(CLI::Range(1, 8))
    ->capture_default_str();
  view->add_flag("--no-lod", o.NoLod,
    "Draw the full terrain, roads and buildings while the camera moves (no interaction level of detail)");
  view->add_flag("-v,--verbose", o.Verbose, "Show VTK's own warnings");
  return view;
}

int RunView(const ViewOptions& o)
{
  vtkNew<vtkStringOutputWindow> quietWindow;
  if (!o.Verbose)
  {
    Quiet(quietWindow);
  }
  try
  {
    int w = 0, h = 0;
    if (!ParseSize(o.Size, w, h))
    {
      throw minibay::SceneError("--size: expected WxH (for example 1280x720), got '" + o.Size + "'");
    }
    CheckSize(w, h);
    std::string events, error;
    if (!o.Events.empty() && !minibay::ReadInputFile(o.Events, minibay::TextFileLimit, events, error))
    {
      throw minibay::SceneError(o.Events + ": --events: cannot open event file (" + error + ")");
    }
    if (o.TimeGiven && !minibay::CheckSceneTime(o.Time, error))
    {
      throw minibay::SceneError("--time: " + error);
    }
    // Load and build before any window exists: a bad scene opens none.
    minibay::Scene scene;
    scene.Load(o.Scene);
    scene.SetInteractive(true);
    if (auto* world = scene.FindSection<minibay::WorldSection>())
    {
      world->SetWaitForTiles(false); // tiles refine as they arrive
    }
    if (auto* clouds = scene.FindSection<minibay::CloudsSection>())
    {
      clouds->SetDriftMode(o.Drift == "move" ? minibay::CloudsSection::MoveGrid
                                             : minibay::CloudsSection::Rebake);
    }
    minibay::CheckDisplay();
    scene.Build(w, h, o.DemDir);
    for (const std::string& warning : scene.GetContext().Warnings)
    {
      std::cerr << "minibay: warning: " << warning << "\n";
    }
    minibay::Viewer viewer(scene);
    viewer.SetScreenshotPattern(o.Screenshot);
    viewer.SetTime(o.TimeGiven ? o.Time : scene.TimeStart);
    viewer.SetPlaying(o.Play);
    viewer.SetInteractiveReduction(o.Reduction);
    viewer.SetInteractionLOD(!o.NoLod);
    if (!events.empty())
    {
      scene.GetRenderWindow()->Render();
      viewer.PlayEvents(events);
      std::cerr << "minibay: view: " << viewer.GetStatusText() << "\n";
      return 0;
    }
    viewer.Start();
    return 0;
  }
  catch (const std::exception& e)
  {
    std::cerr << "minibay: error: " << e.what() << "\n";
    return 1;
  }
}

/// The world's tiles in the last frame (scenes with a `world`), one line.
void ReportWorld(minibay::Scene& scene)
{
  auto* section = scene.FindSection<minibay::WorldSection>();
  vtkMiniBayWorld* world = section ? section->GetWorld() : nullptr;
  if (world)
  {
    std::cerr << "minibay: world: " << world->GetNumberOfDrawnTiles() << " tiles, "
              << world->GetNumberOfDrawnTriangles() << " triangles drawn; tile cache "
              << static_cast<long long>(world->GetCacheMiB() + 0.5) << " MiB (peak "
              << static_cast<long long>(world->GetPeakCacheMiB() + 0.5) << " MiB)\n";
  }
}

int RunBake(const minibay::BakeOptions& o, bool quiet)
{
  vtkNew<vtkStringOutputWindow> quietWindow;
  Quiet(quietWindow); // errors come back as one SceneError line
  try
  {
    const std::string summary = minibay::Bake(o);
    if (!quiet)
    {
      std::cerr << "minibay: " << summary << "\n";
    }
    return 0;
  }
  catch (const minibay::SceneError& e)
  {
    std::cerr << "minibay: error: " << e.what() << "\n";
    return 1;
  }
  catch (const std::exception& e)
  {
    return ReportUnexpected(o.Scene.empty() ? std::string("bake") : o.Scene, e);
  }
}
}

/// `minibay render` options.
struct RenderOptions
{
  std::string Scene, Output = "minibay.png", Size = "1280x720", DemDir, Time;
  double Fps = 24.0;
  bool TimeGiven = false, Quiet = false, Verbose = false;
  int Frames = 0;
};

/// `minibay render`: a scene file to a PNG (or a PNG sequence).
CLI::App* AddRenderCommand(CLI::App& app, RenderOptions& o)
{
  CLI::App* render = app.add_subcommand("render", "Render a scene file to a PNG (or a PNG sequence)");
  render->add_option("scene", o.Scene, "Scene file (JSON, see docs/scene-format.md)")->required();
  render->add_option("-o,--output", o.Output, "Output PNG; with --frames, frames are numbered")
    ->capture_default_str();
  render->add_option("--size", o.Size, "Image size WxH")->capture_default_str();
  render->add_option("--dem-dir", o.DemDir,
    "Folder holding the USGS DEMs (default: $MINIBAY_DEM_DIR, else the build's default)");
  render->add_option("--time", o.Time, "Scene time: seconds, or a clock time HH:MM:SS")
    ->each([&o](const std::string&) { o.TimeGiven = true; });
  render->add_option("--frames", o.Frames, "Render an animation of N frames")->check(CLI::Range(1, 100000));
  render->add_option("--fps", o.Fps, "Frames per second of scene time")->check(CLI::Range(0.001, 1000.0))
    ->capture_default_str();
  render->add_flag("-q,--quiet", o.Quiet, "No progress bar");
  render->add_flag("-v,--verbose", o.Verbose, "Show VTK's own warnings");
  return render;
}

/// The frames of a built scene from scene time t0: one PNG, or a numbered sequence.
void RenderFrames(minibay::Scene& scene, const RenderOptions& o, double t0)
{
  if (o.Frames <= 0)
  {
    scene.SetTime(t0);
    scene.RenderToPNG(o.Output);
    if (!o.Quiet)
    {
      ReportWorld(scene);
      std::cerr << "minibay: wrote " << o.Output << "\n";
    }
    return;
  }
  const bool bar = !o.Quiet && isatty(fileno(stderr));
  for (int i = 0; i < o.Frames; ++i)
  {
    scene.SetTime(t0 + i / o.Fps);
    scene.RenderToPNG(minibay::NumberedFileName(o.Output, i));
    if (bar)
    {
      Progress(i + 1, o.Frames, o.Quiet);
    }
  }
  if (!o.Quiet)
  {
    std::cerr << "minibay: wrote " << o.Frames << " frames, " << minibay::NumberedFileName(o.Output, 0)
              << " to " << minibay::NumberedFileName(o.Output, o.Frames - 1) << "\n";
  }
}

/// `minibay render`'s work: 0, or 1 after one "minibay: error: ..." line.
int RunRender(const RenderOptions& o)
{
  vtkNew<vtkStringOutputWindow> quietWindow;
  if (!o.Verbose)
  {
    // Errors reach the user as one line each through SceneError (observers
    // still see every VTK error); VTK's own multi-line reports are kept out.
    Quiet(quietWindow);
  }
  try
  {
    int w = 0, h = 0;
    if (!ParseSize(o.Size, w, h))
    {
      throw minibay::SceneError("--size: expected WxH (for example 1280x720), got '" + o.Size + "'");
    }
    CheckSize(w, h);
    const double time = o.TimeGiven ? ParseTime(o.Time) : 0.0;
    minibay::Scene scene;
    scene.Load(o.Scene);
    // Before the (long) build: the output is no FIFO, device, folder or input.
    minibay::CheckWritable(
      o.Frames > 0 ? minibay::NumberedFileName(o.Output, 0) : o.Output, "output image");
    minibay::CheckDisplay();
    scene.Build(w, h, o.DemDir);
    for (const std::string& warning : scene.GetContext().Warnings)
    {
      std::cerr << "minibay: warning: " << warning << "\n";
    }
    RenderFrames(scene, o, o.TimeGiven ? time : scene.TimeStart);
    return 0;
  }
  catch (const minibay::SceneError& e)
  {
    std::cerr << "minibay: error: " << e.what() << "\n";
    return 1;
  }
  catch (const std::exception& e)
  {
    return ReportUnexpected(o.Scene, e);
  }
}

int main(int argc, char* argv[])
{
  CLI::App app{ "minibay: render the San Francisco Bay Area in 3D from MiniBay scene files" };
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("minibay ") + MINIBAY_VERSION_STRING);

  RenderOptions renderOptions;
  AddRenderCommand(app, renderOptions);
  minibay::BakeOptions bakeOptions;
  bool bakeQuiet = false;
  CLI::App* bake = AddBakeCommand(app, bakeOptions, bakeQuiet);
  ViewOptions viewOptions;
  CLI::App* view = AddViewCommand(app, viewOptions);
  minibay::ExportOptions exportOptions;
  bool exportQuiet = false;
  CLI::App* exportCmd = AddExportCommand(app, exportOptions, exportQuiet);

  try
  {
    app.parse(argc, argv);
  }
  catch (const CLI::ParseError& e)
  {
    // --help and --version exit 0; every usage error exits 2.
    return app.exit(e) == 0 ? 0 : 2;
  }
  if (bake->parsed())
  {
    return RunBake(bakeOptions, bakeQuiet);
  }
  if (view->parsed())
  {
    return RunView(viewOptions);
  }
  if (exportCmd->parsed())
  {
    return minibay::RunExport(exportOptions, exportQuiet);
  }
  return RunRender(renderOptions);
}
