"""Opens a run's ParaView files with ParaView itself and prints what it sees.

Usage (ParaView's Python, Debian packages paraview and python3-paraview):
    pvbatch scripts/check_paraview_output.py RESULTS_FOLDER

Reads fluid.xdmf with both XDMF readers (point count, times, point and
cell arrays and their ranges at the last time, the velocity probed at two points at the
first time) and membrane.pvd (cell count and arrays).
"""
import os
import sys

from paraview import servermanager
from paraview.simple import PVDReader, ProbeLocation, XDMFReader, Xdmf3ReaderT

folder = sys.argv[1]
fluid = os.path.join(folder, "fluid.xdmf")
for name, reader in (("Xdmf3ReaderT", Xdmf3ReaderT(FileName=fluid)),
                     ("XDMFReader", XDMFReader(FileNames=[fluid]))):
    times = list(reader.TimestepValues)
    reader.UpdatePipeline(times[-1])
    info = reader.GetDataInformation()
    print(f"{name}: {info.GetNumberOfPoints()} points, "
          f"{info.GetNumberOfCells()} cells, times {times}")
    for array in reader.PointData.keys():
        print(f"  {array}: range {reader.PointData[array].GetRange(-1)}")
    for array in reader.CellData.keys():
        print(f"  {array} (cells): range {reader.CellData[array].GetRange(-1)}")
for point in ([0.0, 4.0, 0.0], [3.0, -2.0, 1.0]):
    probe = ProbeLocation(Input=Xdmf3ReaderT(FileName=fluid),
                          ProbeType="Fixed Radius Point Source")
    probe.ProbeType.Center = point
    probe.UpdatePipeline(0.0)
    data = servermanager.Fetch(probe)
    print(f"velocity at {point}, first time: "
          f"{data.GetPointData().GetArray('velocity').GetTuple3(0)}")
membrane = PVDReader(FileName=os.path.join(folder, "membrane.pvd"))
membrane.UpdatePipeline()
print(f"membrane: {membrane.GetDataInformation().GetNumberOfCells()} cells, "
      f"arrays {list(membrane.CellData.keys())}")
