"""Draws a spudsim run with ParaView, off screen, to a PNG: the potatoes as spheres coloured by speed (the
paper's Fig 9), the machine's parts as surfaces, a metering run's sensor zones as outlines. It reads the
run's results.xdmf (src/io/xdmf_writer.h), which every `spudsim run` writes beside results.h5.

    xvfb-run -a pvpython tools/paraview/show_run.py out/baseline --time 3 --png fig9_paraview.png
    pvpython --force-offscreen-rendering tools/paraview/show_run.py out/baseline   # a ParaView built
                                                                                   # with EGL or OSMesa

Debian's paraview package (5.11) is built for X: it needs a display, which xvfb-run (package xvfb) gives.
Options: --time T (s; the nearest frame, default the last), --png PATH (default <run>/paraview.png),
--size WxH (default 1600x1000), --speed-max V (m/s, the top of the colour bar; default 2, as
`spudsim render`), --part-opacity A (default 0.35, so that the potatoes inside the boxes show), --reader
xdmf2|xdmf3 (ParaView's "XDMF Reader", the default, or its "Xdmf3 Reader").

The same in the ParaView window: open results.xdmf, Extract Block "spheres", Glyph (Glyph Type Sphere,
Scale Array radius, Scale Factor 2, Glyph Mode All Points), colour by speed; Extract Block of the parts,
Surface.
"""
import argparse
import os
import re
import sys
import xml.etree.ElementTree as ET

from paraview import simple as pv  # pvpython's own module: run this script with pvpython, not python3


def arguments(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("run", help="a run's output folder, or its results.xdmf")
    p.add_argument("--time", type=float, help="s; the nearest frame (default: the last)")
    p.add_argument("--png", help="the picture (default: <run>/paraview.png)")
    p.add_argument("--size", default="1600x1000", help="W x H pixels")
    p.add_argument("--speed-max", type=float, default=2.0, help="m/s, the top of the colour bar")
    p.add_argument("--part-opacity", type=float, default=0.35)
    p.add_argument("--reader", choices=("xdmf2", "xdmf3"), default="xdmf2")
    a = p.parse_args(argv)
    a.xdmf = os.path.join(a.run, "results.xdmf") if os.path.isdir(a.run) else a.run
    if not os.path.isfile(a.xdmf):
        p.error(f"{a.xdmf}: no such file (spudsim run writes results.xdmf beside results.h5)")
    a.png = a.png or os.path.join(os.path.dirname(os.path.abspath(a.xdmf)), "paraview.png")
    try:
        a.width, a.height = (int(v) for v in a.size.lower().split("x"))
    except ValueError:
        p.error(f"--size {a.size}: expected W x H, e.g. 1600x1000")
    return a


def block_names(xdmf):
    """The grids of the file's first time step by kind: parts (Triangle), zones (Hexahedron); the potatoes'
    grid is "spheres" (xdmf_writer.h)."""
    step = ET.parse(xdmf).getroot().find("Domain/Grid/Grid")
    kinds = {"Triangle": [], "Hexahedron": []}
    for grid in step.findall("Grid"):
        kind = grid.find("Topology").get("TopologyType")
        if kind in kinds:
            kinds[kind].append(grid.get("Name"))
    return kinds["Triangle"], kinds["Hexahedron"]


def selector(name):
    """ParaView's block selector for a grid name: its data assembly keeps letters, digits, '_', '-' and '.'
    and replaces the rest with '_' (a name may not start with a digit)."""
    node = re.sub(r"[^A-Za-z0-9_.\-]", "_", name)
    return "//" + ("_" + node if node[:1].isdigit() or node[:1] in "-." else node)


def extract(source, names):
    return pv.MergeBlocks(Input=pv.ExtractBlock(Input=source, Selectors=[selector(n) for n in names]))


def main(argv):
    a = arguments(argv)
    parts, zones = block_names(a.xdmf)
    if a.reader == "xdmf2":
        run = pv.XDMFReader(registrationName="run", FileNames=[a.xdmf])
    else:
        run = pv.Xdmf3ReaderS(registrationName="run", FileName=[a.xdmf])
    times = list(run.TimestepValues) if run.TimestepValues else [0.0]
    time = times[-1] if a.time is None else min(times, key=lambda t: abs(t - a.time))

    view = pv.CreateView("RenderView")
    view.ViewSize = [a.width, a.height]
    view.ViewTime = time
    view.Background = [1, 1, 1]
    view.OrientationAxesVisibility = 0

    # The potatoes: one sphere per potato sphere, its radius from the file (a Sphere glyph has radius 0.5).
    glyph = pv.Glyph(Input=extract(run, ["spheres"]), GlyphType="Sphere")
    glyph.ScaleArray = ["POINTS", "radius"]
    glyph.ScaleFactor = 2.0
    glyph.GlyphMode = "All Points"
    glyph.OrientationArray = ["POINTS", "No orientation array"]
    glyph.GlyphType.ThetaResolution = 16
    glyph.GlyphType.PhiResolution = 12
    shown = pv.Show(glyph, view)
    pv.ColorBy(shown, ("POINTS", "speed"))
    lut = pv.GetColorTransferFunction("speed")
    lut.ApplyPreset("Jet", True)  # blue-cyan-green-yellow-red, as EDEM and `spudsim render` colour speed
    lut.RescaleTransferFunction(0.0, a.speed_max)
    shown.SetScalarBarVisibility(view, True)
    bar = pv.GetScalarBar(lut, view)
    bar.Title, bar.ComponentTitle = "speed", "m/s"

    if parts:
        machine = pv.Show(extract(run, parts), view)
        pv.ColorBy(machine, None)
        machine.AmbientColor = machine.DiffuseColor = [0.62, 0.64, 0.68]
        machine.Opacity = a.part_opacity
    if zones:
        boxes = pv.Show(extract(run, zones), view)
        pv.ColorBy(boxes, None)
        boxes.SetRepresentationType("Outline")
        boxes.AmbientColor = boxes.DiffuseColor = [0.1, 0.1, 0.1]

    # The main view of `spudsim render`: from -y, z up, the whole device framed.
    view.CameraPosition, view.CameraFocalPoint, view.CameraViewUp = [0, -1, 0], [0, 0, 0], [0, 0, 1]
    view.ResetCamera(False)
    pv.Render(view)
    pv.SaveScreenshot(a.png, view, ImageResolution=[a.width, a.height], TransparentBackground=0)
    print(f"{a.png}: t = {time:g} s of {a.xdmf}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
