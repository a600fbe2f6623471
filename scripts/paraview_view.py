"""The standard pictures of a spatula run, rendered by ParaView.

    pvbatch scripts/paraview_view.py OUTPUT_DIRECTORY [PICTURE_DIRECTORY]

(on a machine without a display: xvfb-run -a pvbatch ..., or pvbatch
--force-offscreen-rendering ...). For each of the events b, c, d, e that the
run reached (summary.json), strip-<event>.png shows the deformed strip
coloured by its von Mises stress, the cells' edges drawn, with the pad's
contact points on it coloured by stick (1) and slip (2); pad-<event>.png
plots the gap, the normal and the tangential traction along the pad (over the
reference X). The run must have written VTU files (Output/VTU interval > 0):
it writes them at every event. Prints one line per picture written.
"""
import json
import os
import sys

from paraview.simple import (ColorBy, CreateView, Delete, GetColorTransferFunction,
                             GetScalarBar, ResetCamera, SaveScreenshot, Show, Text,
                             XMLUnstructuredGridReader)

NAMES = {"b": "b: peeling starts", "c": "c: largest force", "d": "d: last attached",
         "e": "e: detached"}


def strip_picture(run, out, event, point):
    step = point["step"]
    solution = XMLUnstructuredGridReader(FileName=[os.path.join(run, f"solution-{step:05d}.vtu")])
    pad = XMLUnstructuredGridReader(FileName=[os.path.join(run, f"pad-{step:05d}.vtu")])
    view = CreateView("RenderView")
    view.ViewSize = [1400, 600]
    view.OrientationAxesVisibility = 0
    view.Background = [1, 1, 1]
    view.UseColorPaletteForBackground = 0
    strip = Show(solution, view)
    strip.SetRepresentationType("Surface With Edges")
    ColorBy(strip, ("POINTS", "von_Mises_GPa"))
    strip.SetScalarBarVisibility(view, True)
    stress = GetColorTransferFunction("von_Mises_GPa")
    stress.ApplyPreset("Viridis (matplotlib)", True)
    bar = GetScalarBar(stress, view)
    bar.Title = "von Mises (GPa)"
    bar.ComponentTitle = ""
    bar.TitleColor = bar.LabelColor = [0, 0, 0]
    line = Show(pad, view)
    line.SetRepresentationType("Points")
    line.PointSize = 6
    ColorBy(line, ("POINTS", "state_free0_stick1_slip2" if "state_free0_stick1_slip2"
                   in pad.PointData.keys() else "gap_nm"))
    title = Text(Text=f"{NAMES[event]}: ubar = {point['ubar_nm']:.3f} nm, "
                      f"alpha = {point['alpha_deg']:.3f} deg, F = {point['F_res_nN']:.1f} nN")
    label = Show(title, view)
    label.Color = [0, 0, 0]
    label.FontSize = 14
    view.CameraParallelProjection = 1
    ResetCamera(view)
    view.CameraParallelScale *= 0.75
    name = os.path.join(out, f"strip-{event}.png")
    SaveScreenshot(name, view, ImageResolution=[1400, 600])
    for source in (title, pad, solution):
        Delete(source)
    Delete(view)
    return name


def pad_picture(run, out, event, point):
    pad = XMLUnstructuredGridReader(FileName=[os.path.join(run, f"pad-{point['step']:05d}.vtu")])
    view = CreateView("XYChartView")
    view.ViewSize = [1000, 500]
    view.ChartTitle = f"{NAMES[event]} (ubar = {point['ubar_nm']:.3f} nm): along the pad"
    view.BottomAxisTitle = "X (nm, reference)"
    chart = Show(pad, view)
    chart.UseIndexForXAxis = 0
    chart.XArrayName = "X_nm"
    shown = [a for a in ("gap_nm", "T_n_GPa", "T_t_GPa") if a in pad.PointData.keys()]
    chart.SeriesVisibility = shown
    # The tractions on the left axis, the gap (nm, far larger) on the right.
    chart.SeriesPlotCorner = ["gap_nm", "1", "T_n_GPa", "0", "T_t_GPa", "0"]
    view.LeftAxisTitle = "traction (GPa)"
    view.RightAxisTitle = "gap (nm)"
    view.RightAxisUseCustomRange = 1
    view.RightAxisRangeMinimum = 0.
    view.RightAxisRangeMaximum = 2.
    name = os.path.join(out, f"pad-{event}.png")
    SaveScreenshot(name, view, ImageResolution=[1000, 500])
    Delete(pad)
    Delete(view)
    return name


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    run = sys.argv[1]
    out = sys.argv[2] if len(sys.argv) > 2 else run
    os.makedirs(out, exist_ok=True)
    points = json.load(open(os.path.join(run, "summary.json")))["points"]
    for event in "bcde":
        if event not in points:
            continue
        if not os.path.exists(os.path.join(run, f"solution-{points[event]['step']:05d}.vtu")):
            sys.exit(f"paraview_view: {run} has no VTU files of {event} "
                     "(run it with Output/VTU interval > 0)")
        for picture in (strip_picture, pad_picture):
            print(picture(run, out, event, points[event]), flush=True)


if __name__ == "__main__":
    main()
