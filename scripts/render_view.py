#!/usr/bin/python3
"""Rendered 3D views of a bonded run (a crushed grain, a Brazilian or uniaxial specimen),
offscreen with VTK, for a paper's figure beside fragdem plot's curves:

  view_fragments.png    the spheres at the end, coloured by fragment (the bonded pieces),
                        the largest in distinct colours and the rest (single balls, dust) grey;
  view_cracks_peak.png  the spheres, pale, with the bonds broken by the peak as red points
                        (the first peak's count for a crush, cracks_100_count for concrete);
  view_cracks_end.png   the same with every broken bond of the run.

Usage: scripts/render_view RUN_DIR   (the wrapper runs this under xvfb-run when there is no
display).  Reads the last snapshots/particles_*.vtu (the run's end), bond_breaks.csv and
run.json; writes the PNGs into RUN_DIR and adds them to its fragdem_manifest.txt.
"""
import csv
import glob
import json
import os
import sys

import vtk

# Okabe and Ito's colour-blind-safe colours (as the curves of fragdem plot), without yellow.
PALETTE = [(0.0, 0.447, 0.698), (0.835, 0.369, 0.0), (0.0, 0.620, 0.451), (0.800, 0.475, 0.655),
           (0.902, 0.624, 0.0), (0.337, 0.706, 0.914), (0.2, 0.2, 0.2)]
GREY = (0.78, 0.78, 0.78)


def last_snapshot(run_dir):
    files = sorted(glob.glob(os.path.join(run_dir, "snapshots", "particles_*.vtu")))
    if not files:
        sys.exit(f"render_view: no snapshots/particles_*.vtu in {run_dir}")
    reader = vtk.vtkXMLUnstructuredGridReader()
    reader.SetFileName(files[-1])
    reader.Update()
    return reader.GetOutput()


def broken_bonds(run_dir, count=None):
    points = vtk.vtkPoints()
    path = os.path.join(run_dir, "bond_breaks.csv")
    if os.path.exists(path):
        with open(path, newline="") as f:
            for k, row in enumerate(csv.DictReader(f)):
                if count is not None and k >= count:
                    break
                points.InsertNextPoint(float(row["x"]), float(row["y"]), float(row["z"]))
    poly = vtk.vtkPolyData()
    poly.SetPoints(points)
    return poly


def sphere_actor(grid, colours=None, opacity=1.0):
    """Spheres of the particles' radii, coloured per particle (RGB 0-255) or grey."""
    source = vtk.vtkSphereSource()
    source.SetThetaResolution(12)
    source.SetPhiResolution(8)
    source.SetRadius(1.0)
    mapper = vtk.vtkGlyph3DMapper()
    mapper.SetInputData(grid)
    mapper.SetSourceConnection(source.GetOutputPort())
    mapper.SetScaleArray("radius")
    mapper.SetScaleModeToScaleByMagnitude()
    actor = vtk.vtkActor()
    actor.SetMapper(mapper)
    if colours is not None:
        grid.GetPointData().AddArray(colours)
        mapper.SetScalarModeToUsePointFieldData()
        mapper.SelectColorArray(colours.GetName())
        mapper.SetColorModeToDirectScalars()
    else:
        mapper.ScalarVisibilityOff()
        actor.GetProperty().SetColor(*GREY)
    actor.GetProperty().SetOpacity(opacity)
    return actor


def fragment_colours(grid):
    """A colour per particle: the seven largest fragments (by balls) distinct, the rest grey."""
    array = grid.GetPointData().GetArray("fragment")
    n = grid.GetNumberOfPoints()
    labels = [int(array.GetValue(i)) for i in range(n)] if array is not None else [0] * n
    sizes = {}
    for label in labels:
        sizes[label] = sizes.get(label, 0) + 1
    ranked = sorted((s, l) for l, s in sizes.items() if s > 1)[::-1][: len(PALETTE)]
    colour_of = {label: PALETTE[k] for k, (_, label) in enumerate(ranked)}
    colours = vtk.vtkUnsignedCharArray()
    colours.SetName("colour")
    colours.SetNumberOfComponents(3)
    for label in labels:
        r, g, b = colour_of.get(label, GREY)
        colours.InsertNextTuple3(int(255 * r), int(255 * g), int(255 * b))
    return colours, len(ranked)


def render(actors, path, title, note=""):
    renderer = vtk.vtkRenderer()
    renderer.SetBackground(1, 1, 1)
    for a in actors:
        renderer.AddActor(a)
    text = vtk.vtkTextActor()
    text.SetInput(title)
    text.GetTextProperty().SetColor(0, 0, 0)
    text.GetTextProperty().SetFontSize(20)
    text.SetPosition(12, 12)
    renderer.AddActor2D(text)
    window = vtk.vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.AddRenderer(renderer)
    window.SetSize(1000, 800)
    camera = renderer.GetActiveCamera()
    camera.SetPosition(1, -1.6, 0.8)  # oblique, from the front: a platen axis along z stays vertical
    camera.SetFocalPoint(0, 0, 0)
    camera.SetViewUp(0, 0, 1)
    renderer.ResetCamera()
    camera.Zoom(1.15)
    window.Render()
    grab = vtk.vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.Update()
    writer = vtk.vtkPNGWriter()
    writer.SetFileName(path)
    writer.SetInputConnection(grab.GetOutputPort())
    writer.Write()
    print(f"wrote {path}{note}")


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    run_dir = sys.argv[1]
    grid = last_snapshot(run_dir)
    results = {}
    try:
        with open(os.path.join(run_dir, "run.json")) as f:
            info = json.load(f)
        results = info.get("results", {})
        name = info.get("name", os.path.basename(run_dir))
    except (OSError, ValueError):
        name = os.path.basename(run_dir)
    written = []

    colours, shown = fragment_colours(grid)
    path = os.path.join(run_dir, "view_fragments.png")
    render([sphere_actor(grid, colours)], path, f"{name}: fragments at the end ({shown} largest coloured)")
    written.append(path)

    peak = results.get("broken_bonds_at_peak", results.get("cracks_100_count"))
    for label, count in (("peak", None if peak is None else int(peak)), ("end", None)):
        if label == "peak" and count is None:
            continue
        cracks = broken_bonds(run_dir, count)
        glyph = vtk.vtkSphereSource()
        glyph.SetRadius(1.0)
        pts = vtk.vtkGlyph3DMapper()
        pts.SetInputData(cracks)
        pts.SetSourceConnection(glyph.GetOutputPort())
        pts.SetScaleFactor(0.6 * grid.GetPointData().GetArray("radius").GetRange()[0])
        crack_actor = vtk.vtkActor()
        crack_actor.SetMapper(pts)
        crack_actor.GetProperty().SetColor(0.75, 0.10, 0.10)
        path = os.path.join(run_dir, f"view_cracks_{label}.png")
        what = "by the peak" if label == "peak" else "by the end"
        render([sphere_actor(grid, opacity=0.18), crack_actor], path,
               f"{name}: {cracks.GetNumberOfPoints()} bonds broken {what}",
               f" ({cracks.GetNumberOfPoints()} broken bonds)")
        written.append(path)

    manifest = os.path.join(run_dir, "fragdem_manifest.txt")
    if os.path.exists(manifest):
        with open(manifest) as f:
            listed = set(f.read().split("\n"))
        with open(manifest, "a") as f:
            for p in written:
                if os.path.basename(p) not in listed:
                    f.write(os.path.basename(p) + "\n")


if __name__ == "__main__":
    main()
