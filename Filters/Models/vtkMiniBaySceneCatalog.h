// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkMiniBaySceneCatalog
 * @brief   every object of a scene by unique id: data, shading choice and placement
 *
 * An entry holds an object's data (a data object or an upstream output
 * port), its shading choice (a style name that the rendering side applies
 * if it knows it, e.g. "pbr" or "toon"), and its placement: longitude,
 * latitude, altitude and altitude mode, heading, pitch, roll and scale. Each
 * entry owns a vtkMiniBayModelPlacement filter; GetOutputPort(id) is the
 * placed object, in the catalog's frame.
 *
 * Ids are unique. Objects made from a list get `<prefix>-<i>` (AddEntries:
 * BART-0, BART-1, ...). Insert, look up, update and remove are hash-map
 * operations (constant average time). A duplicate id on insert, or an
 * unknown id anywhere else, is a vtkErrorMacro naming the id and a false
 * return; the catalog is left unchanged.
 *
 * Updating an entry modifies only that entry's placement filter, so a
 * pipeline update re-executes only what depends on it (VTK MTime);
 * GetPlacement(id)->GetExecutionCount() counts its executions. Changing the
 * shading choice changes the entry's ShadingTime, not its data.
 *
 * @sa vtkMiniBayModelPlacement
 */
#ifndef vtkMiniBaySceneCatalog_h
#define vtkMiniBaySceneCatalog_h

#include "MiniBayModelsModule.h" // For export macro
#include "vtkObject.h"

#include <memory> // For the implementation pointer
#include <string> // For ids

class vtkAlgorithmOutput;
class vtkDataObject;
class vtkMiniBayModelPlacement;
class vtkStringArray;

class MINIBAYMODELS_EXPORT vtkMiniBaySceneCatalog : public vtkObject
{
public:
  static vtkMiniBaySceneCatalog* New();
  vtkTypeMacro(vtkMiniBaySceneCatalog, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Frame origin of every entry (lon, lat degrees; alt meters). Default
   * vtkMiniBayFrame::GetDefaultOrigin(). Applies to existing entries too.
   */
  void SetOrigin(double lon, double lat, double alt);
  void SetOrigin(const double origin[3]) { this->SetOrigin(origin[0], origin[1], origin[2]); }
  vtkGetVector3Macro(Origin, double);
  ///@}

  /**
   * The terrain used by entries in RELATIVE_TO_TERRAIN mode (input 1 of
   * every placement filter). nullptr removes it.
   */
  void SetTerrainConnection(vtkAlgorithmOutput* terrain);

  ///@{
  /**
   * Insert an entry. Fails (false, error) if the id is empty or already used.
   */
  bool AddEntry(const std::string& id, vtkDataObject* data);
  bool AddEntryConnection(const std::string& id, vtkAlgorithmOutput* port);
  ///@}

  /**
   * Insert `count` entries `<prefix>-0` .. `<prefix>-<count-1>` sharing one
   * data object. All or nothing: fails if any id is taken.
   */
  bool AddEntries(const std::string& prefix, int count, vtkDataObject* data);

  /// The id of the i-th object of a list: `<prefix>-<i>`.
  static std::string ListId(const std::string& prefix, int i);

  /// Remove an entry (false, error if unknown).
  bool RemoveEntry(const std::string& id);
  /// Remove every entry.
  void RemoveAllEntries();
  /// Whether an id is in the catalog (no error).
  bool HasEntry(const std::string& id) const;
  int GetNumberOfEntries() const;
  /// All ids, sorted.
  void GetIds(vtkStringArray* ids) const;

  ///@{
  /**
   * Update an entry. Each returns false (with an error) for an unknown id
   * and, for placement values, leaves the entry unchanged if a value is not
   * valid (see vtkMiniBayModelPlacement::CheckPlacement).
   */
  bool SetPosition(const std::string& id, double lon, double lat, double alt);
  bool SetRotation(const std::string& id, double heading, double pitch, double roll);
  bool SetScale(const std::string& id, double metersPerUnit);
  bool SetAltitudeMode(const std::string& id, int mode);
  bool SetModelAxes(const std::string& id, int axes);
  bool SetShading(const std::string& id, const std::string& shading);
  bool SetData(const std::string& id, vtkDataObject* data);
  ///@}

  /// Shading choice of an entry ("" if none or unknown id, with an error for the latter).
  std::string GetShading(const std::string& id) const;
  /// When an entry's shading last changed (0 for an unknown id).
  vtkMTimeType GetShadingTime(const std::string& id) const;

  /// The entry's placement filter (nullptr and an error for an unknown id).
  vtkMiniBayModelPlacement* GetPlacement(const std::string& id) const;
  /// The placed object (nullptr and an error for an unknown id).
  vtkAlgorithmOutput* GetOutputPort(const std::string& id) const;

protected:
  vtkMiniBaySceneCatalog();
  ~vtkMiniBaySceneCatalog() override;

  double Origin[3];

private:
  vtkMiniBaySceneCatalog(const vtkMiniBaySceneCatalog&) = delete;
  void operator=(const vtkMiniBaySceneCatalog&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Impl;
};

#endif
