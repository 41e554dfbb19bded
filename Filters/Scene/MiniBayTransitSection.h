// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MiniBayTransitSection.h
 * @brief The scene file's `transit` section: a GTFS feed's lines in their
 * route colors (ribbons or tubes on the terrain), its stations (markers with
 * billboard name labels), and every train running at the scene time, its
 * cars instanced and tinted by route color. Each running train is a catalog
 * entry `<idPrefix>-<run>` whose data carries its `TripId`.
 *
 * The cars are drawn at the detail their size on screen asks for
 * (vtkMiniBayCarLOD, at every render of the scene's renderer): the model
 * where a car is at least `trains.modelPixels` long on screen, one box
 * below (or one line below `trains.linePixels`), none under a pixel; far trains are drawn larger than life along
 * their track so that a car is at least `trains.minPixels` long on screen.
 */
#ifndef MiniBayTransitSection_h
#define MiniBayTransitSection_h

#include "MiniBayCarGlyphs.h"
#include "MiniBayScene.h"
#include "MiniBayStyle.h"

#include <vtkActor.h>
#include <vtkGlyph3DMapper.h>
#include <MiniBayTransitLinesParameters.h>
#include <MiniBayTransitParameters.h>
#include <vtkMiniBayCarLOD.h>
#include <vtkMiniBayGTFSReader.h>
#include <vtkMiniBayLabels.h>
#include <vtkWeakPointer.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <array>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace minibay
{
class TransitSection : public SceneSection
{
public:
  TransitSection() = default;
  ~TransitSection() override;
  TransitSection(const TransitSection&) = delete;
  TransitSection& operator=(const TransitSection&) = delete;
  const char* Key() const override { return "transit"; }
  int Order() const override { return 65; }
  void Parse(const nlohmann::json& value, const JsonReader& reader) override;
  void Build(SceneContext& context) override;
  void SetTime(SceneContext& context, double t) override;

  /// The feed reader (null before Build).
  vtkMiniBayGTFSReader* GetReader() const { return this->Reader; }
  /// The cars' levels of detail (null before Build).
  vtkMiniBayCarLOD* GetCarLOD() const { return this->CarLOD; }
  /// Line, station-marker and car actors (car actors: one per model part, then the far cars' box).
  vtkActor* GetLinesActor() const { return this->LinesActor; }
  vtkActor* GetStationsActor() const { return this->StationsActor; }
  const std::vector<vtkSmartPointer<vtkActor>>& GetCarActors() const { return this->CarActors; }
  /// The station names (billboards at the label anchors; null with stations.labels off).
  vtkMiniBayLabels* GetLabels() const { return this->Labels; }
  /// Catalog ids of the trains running at the last SetTime.
  const std::set<std::string>& GetTrainIds() const { return this->TrainIds; }

private:
  ///@{
  /// Parse's parts: `transit.lines`, `transit.stations`, `transit.trains`.
  void ParseLines(const nlohmann::json& lines, const JsonReader& reader);
  void ParseStations(const nlohmann::json& stations, const JsonReader& reader);
  void ParseTrains(const nlohmann::json& trains, const JsonReader& reader);
  ///@}
  /// The feed: beside the scene file, else in $MINIBAY_GTFS_DIR (throws SceneError).
  std::string FeedPath(const SceneContext& ctx) const;
  /// The GTFS reader on the feed with the section's settings, updated.
  void BuildReader(SceneContext& ctx, const std::string& feed, const std::string& date);
  /// The reader's warnings (the first five) and a time zone other than time.timeZone.
  void ReportReaderWarnings(SceneContext& ctx) const;
  /// A white disc at every station.
  void BuildMarkers(SceneContext& ctx, vtkPolyData* stations, double k);
  /// The stations' names on billboards, decluttered by stations.labelSpacing.
  void BuildLabels(SceneContext& ctx, vtkPolyData* stations, double k);
  /// The reader's cars to the levels of detail, lifted onto the lines (no copy).
  void UpdateCars(SceneContext& ctx);
  /// Before each render: the cars' levels for the camera, each level's tint arrays.
  void UpdateLevels();
  /// One catalog entry per running train (added, moved, removed).
  void UpdateCatalog(SceneContext& ctx);
  /// The lines (vtkMiniBayTransitLines on the reader's network) and their actor.
  void BuildLines(SceneContext& ctx, double k);
  /// The drawn cars' scale: trains.scale as far as the reader's (clamped) car length follows it.
  double CarScale() const;
  /// The car model's parts (trains.model), or a plain box without one.
  std::vector<CarPart> CarParts(SceneContext& ctx, double k) const;
  /// One glyph mapper and actor per car part (near cars), one for the box (far cars).
  void BuildCars(SceneContext& ctx, double k);
  /// The far cars' lines (vtkMiniBayCarLOD's LINE level) for a car box of bounds `box`.
  void BuildCarLines(SceneContext& ctx, const double* box);
  /// A car glyph mapper on `level`'s cars drawing `part`, colored by its Tint<index> array.
  vtkSmartPointer<vtkGlyph3DMapper> CarMapper(const CarPart& part, int level, size_t index);

  std::string File, Path;
  std::string Feed, ServiceDate, IdPrefix;
  std::vector<std::string> Routes;
  bool Terrain = true;
  std::string LineStyle = "ribbon";
  double LineWidth = TransitLinesParameters::Width.Default;
  double LineHeight = TransitLinesParameters::Height.Default;
  double SharedTrackSpacing = TransitLinesParameters::SharedTrackSpacing.Default;     ///< lines.sharedTrackSpacing
  double SharedTrackTolerance = TransitLinesParameters::SharedTrackTolerance.Default; ///< lines.sharedTrackTolerance
  bool Markers = true, LabelsOn = true;
  double MarkerSize = 60.0, LabelHeight = 70.0, LabelSpacing = 0.0;
  int LabelSize = 14;
  double LabelColor[3] = { 1.0, 1.0, 1.0 };
  std::string Model;
  int Cars = GTFSReaderParameters::NumberOfCars.IntDefault();
  std::map<std::string, int> RouteCars;
  double Tint = 0.7, Scale = 1.0;
  double MinPixels = 0.0, ModelPixels = 20.0; ///< trains.minPixels, trains.modelPixels
  double LinePixels = 0.0;                    ///< trains.linePixels (0: no lines)
  bool Lod = true;                            ///< trains.lod
  // The reader's defaults (MiniBayTransitParameters.h).
  double TrackOffset = GTFSReaderParameters::TrackOffset.Default;
  double CarLength = GTFSReaderParameters::CarLength.Default;
  double CarGap = GTFSReaderParameters::CarGap.Default;
  double BogieSpacing = GTFSReaderParameters::BogieSpacing.Default;
  double Acceleration = GTFSReaderParameters::Acceleration.Default;
  double MaxSpeed = GTFSReaderParameters::MaxSpeed.Default;

  vtkSmartPointer<vtkMiniBayGTFSReader> Reader;
  vtkSmartPointer<vtkActor> LinesActor, StationsActor;
  std::vector<vtkSmartPointer<vtkActor>> CarActors;
  std::vector<vtkSmartPointer<vtkGlyph3DMapper>> CarMappers;
  std::vector<std::array<double, 3>> PartColors; ///< the model's parts
  std::array<double, 3> BoxColor = { { 0.85, 0.86, 0.88 } }; ///< the far cars' box
  vtkSmartPointer<vtkMiniBayLabels> Labels;
  vtkSmartPointer<vtkMiniBayCarLOD> CarLOD;
  vtkWeakPointer<vtkRenderer> Renderer; ///< whose StartEvent updates the levels
  unsigned long RenderObserver = 0;
  std::set<std::string> TrainIds;
};
}

#endif
