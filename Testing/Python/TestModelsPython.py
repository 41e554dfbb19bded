"""Models from Python: read the BART car, place it through the scene catalog,
run a train, and get a clear error for an unknown id."""
import os

from vtkmodules.vtkCommonCore import vtkCommand
from vtkmodules.vtkFiltersSources import vtkPointSource
from minibay.MiniBayModels import (vtkMiniBayGLTFModelReader, vtkMiniBayModelPlacement,
                                    vtkMiniBaySceneCatalog, vtkMiniBayTrainCars,
                                    vtkMiniBayTrainSource)

car = os.path.join(os.environ["MINIBAY_SOURCE_DIR"], "Data", "models", "bart_car.glb")
reader = vtkMiniBayGLTFModelReader()
reader.SetFileName(car)
reader.Update()
assert reader.GetOutput().GetNumberOfBlocks() == 6, reader.GetOutput().GetNumberOfBlocks()

catalog = vtkMiniBaySceneCatalog()
assert catalog.AddEntryConnection("car", reader.GetOutputPort())
assert catalog.SetPosition("car", -122.4187, 37.752, 20.0)
assert catalog.SetRotation("car", 90.0, 0.0, 0.0)
place = catalog.GetPlacement("car")
place.Update()
b = [0.0] * 6
place.GetOutputDataObject(0).GetBounds(b)
assert b[1] - b[0] > 20.0 and b[3] - b[2] < 4.0, b  # heading 90: long along east
assert vtkMiniBaySceneCatalog.ListId("BART", 3) == "BART-3"

errors = []
catalog.AddObserver(vtkCommand.ErrorEvent, lambda obj, ev: errors.append(ev))
assert not catalog.SetScale("nope", 2.0)
assert errors, "an unknown id must raise an error event"

train = vtkMiniBayTrainSource()
train.SetAltitudeMode(vtkMiniBayTrainSource.ABSOLUTE)
train.AddRoutePoint(-122.42, 37.76, 0.0)
train.AddRoutePoint(-122.42, 37.78, 0.0)
train.AddStation("A", -122.42, 37.761)
train.AddStation("B", -122.42, 37.779)
train.AddTrain(0.0, 1)
train.SetTime(60.0)
train.Update()
out = train.GetOutput()
assert out.GetNumberOfPoints() == 8
heading = out.GetPointData().GetArray("Heading").GetValue(0)
assert abs(heading) < 1e-6 or abs(heading - 360.0) < 1e-6, heading  # due north

# The car geometry at every car: 8 copies, each as long as the car, facing north.
cars = vtkMiniBayTrainCars()
cars.SetInputConnection(train.GetOutputPort())
cars.SetModelConnection(reader.GetOutputPort())
cars.Update()
reader.Update()
one = reader.GetOutputDataObject(0).GetNumberOfCells()
assert cars.GetOutput().GetNumberOfCells() == 8 * one, (cars.GetOutput().GetNumberOfCells(), one)
assert cars.GetOutput().GetPointData().GetArray("Colors") is not None
cb = cars.GetOutput().GetBounds()
assert cb[3] - cb[2] > 8 * 20.0 and cb[1] - cb[0] < 4.0, cb  # 8 cars in a row due north
# Bad input: car points without Orientation, a scale of 0.
bad = vtkMiniBayTrainCars()
bad.AddObserver(vtkCommand.ErrorEvent, lambda obj, ev: errors.append("cars"))
points = vtkPointSource()
bad.SetInputConnection(points.GetOutputPort())
bad.SetModelConnection(reader.GetOutputPort())
bad.Update()
assert errors[-1] == "cars" and bad.GetOutput().GetNumberOfPoints() == 0
del errors[:]
cars.AddObserver(vtkCommand.ErrorEvent, lambda obj, ev: errors.append("scale"))
cars.SetScale(0.0)
cars.Update()
assert errors == ["scale"]
print("ok")
