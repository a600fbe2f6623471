"""pvbatch paraview_check.py RUN STEP: the pad's contact points lie on the
bottom of the deformed strip as ParaView reads the files (both in the same,
deformed configuration), and the strip's cells are the mesh's, as high-order
cells. Prints one line, OK or FAILED."""
import sys

import numpy as np
from paraview import servermanager
from paraview.simple import XMLUnstructuredGridReader
from vtk.numpy_interface import dataset_adapter as dsa

run, step = sys.argv[1], int(sys.argv[2])
bulk = dsa.WrapDataObject(servermanager.Fetch(
    XMLUnstructuredGridReader(FileName=[f"{run}/solution-{step:05d}.vtu"])))
pad = dsa.WrapDataObject(servermanager.Fetch(
    XMLUnstructuredGridReader(FileName=[f"{run}/pad-{step:05d}.vtu"])))
points = np.asarray(bulk.Points)[:, :2]
contact = np.asarray(pad.Points)[:, :2]
u = np.asarray(bulk.PointData["displacement_nm"])[:, :2]
# The bulk is drawn deformed: its points moved by the displacement.
moved = np.abs(u).max()
# Every contact point is close to the strip's (deformed) bottom: its distance
# to the nearest bulk point is below a cell's size (200 nm / 60 cells).
nearest = np.array([np.min(np.hypot(*(points - p).T)) for p in contact])
cells = bulk.GetNumberOfCells()
types = set(bulk.CellTypes)
ok = nearest.max() < 200. / 60 and moved > 10. and cells == 60 * 3 and types == {70}
print(("OK     " if ok else "FAILED ") +
      f"pad on the deformed strip: largest distance {nearest.max():.3g} nm, displacement "
      f"{moved:.3g} nm, {cells} cells of VTK types {sorted(types)} (70: Lagrange quadrilateral)")
sys.exit(0 if ok else 1)
