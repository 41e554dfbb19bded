// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MiniBayTrainsSection.h
 * @brief The scene file's `trains` section: lines with stations and timetables,
 * every car drawn with instancing (one draw per car part for all cars).
 */
#ifndef MiniBayTrainsSection_h
#define MiniBayTrainsSection_h

#include "MiniBayScene.h"
#include "MiniBayStyle.h"

#include <vtkActor.h>
#include <vtkAppendPolyData.h>
#include <MiniBayModelsParameters.h>
#include <vtkMiniBayTrainCars.h>
#include <vtkMiniBayTrainSource.h>
#include <vtkSmartPointer.h>

#include <optional>
#include <string>
#include <vector>

namespace minibay
{
class TrainsSection : public SceneSection
{
public:
  const char* Key() const override { return "trains"; }
  int Order() const override { return 60; }
  void Parse(const nlohmann::json& value, const JsonReader& reader) override;
  void Build(SceneContext& context) override;
  void SetTime(SceneContext& context, double t) override;

  struct Point
  {
    double Lon, Lat, Alt;
  };
  struct Station
  {
    std::string Name;
    double Lon, Lat;
  };
  struct Train
  {
    double Depart = 0;
    int Direction = 1;
    std::vector<std::pair<double, double>> Stops;
  };
  struct Line
  {
    std::string Path;
    std::string IdPrefix;
    bool Terrain = true;
    double Height = 0.0;
    std::vector<Point> Route;
    std::vector<Station> Stations;
    // The train source's defaults (MiniBayModelsParameters.h).
    int Cars = TrainSourceParameters::NumberOfCars.IntDefault();
    double CarLength = TrainSourceParameters::CarLength.Default;
    double CarGap = TrainSourceParameters::CarGap.Default;
    double BogieSpacing = TrainSourceParameters::BogieSpacing.Default;
    double MaxSpeed = TrainSourceParameters::MaxSpeed.Default;
    double Acceleration = TrainSourceParameters::Acceleration.Default;
    double Dwell = TrainSourceParameters::DwellTime.Default;
    std::vector<Train> Trains;
  };

  /// The train sources (one per line), for tests and tools.
  const std::vector<vtkSmartPointer<vtkMiniBayTrainSource>>& GetSources() const
  {
    return this->Sources;
  }
  /// The instanced actors (one per car part).
  const std::vector<vtkSmartPointer<vtkActor>>& GetActors() const { return this->Actors; }

private:
  /// The car model's reader (trains.model), updated (throws SceneError naming the known ids).
  vtkAlgorithm* CarModel(SceneContext& ctx) const;
  /// The train source of line `li`, its trains in the catalog, updated.
  vtkSmartPointer<vtkMiniBayTrainSource> BuildSource(
    SceneContext& ctx, size_t li, vtkAlgorithm* carReader);
  /// Line `li`'s trains on its source, each a catalog entry drawing the car model.
  void AddTrains(SceneContext& ctx, size_t li, vtkMiniBayTrainSource* src, vtkAlgorithm* carReader);
  /// A stylized style's cars: vtkMiniBayTrainCars drawn by the stylized mapper.
  void BuildStyledCars(
    SceneContext& ctx, const StyleSettings& style, vtkAlgorithm* carReader, double k);

  std::string File;
  std::string Model;
  std::optional<StyleSettings> Style;
  std::vector<Line> Lines;
  std::vector<vtkSmartPointer<vtkMiniBayTrainSource>> Sources;
  vtkSmartPointer<vtkAppendPolyData> AllCars;
  vtkSmartPointer<vtkMiniBayTrainCars> Cars; ///< the cars as geometry, for stylized styles
  std::vector<vtkSmartPointer<vtkActor>> Actors;
  std::vector<std::pair<int, std::string>> TrainIds; // (line, catalog id) per train
};
}

#endif
