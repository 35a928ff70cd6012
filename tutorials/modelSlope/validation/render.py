"""modelSlope: the deformed slope coloured by the accumulated plastic strain, rendered by ParaView from the
case itself (its case.foam, the OpenFOAM reader), one PNG a time, headless:

  xvfb-run -a -s '-noreset -screen 0 1024x768x24' pvbatch validation/render.py CASE TIME [TIME ...]
  -> CASE/validation/slope_<TIME>.png

The soil cloud's particles are drawn as points at their positions at TIME, coloured by epsilonP
(0 to 0.5, red the most); the wall particles, which have none, grey. Times that the case did not write are
skipped, with a note naming the times it has.
"""
import os
import sys

from paraview.simple import (ColorBy, GetActiveViewOrCreate, GetColorTransferFunction, GetScalarBar, MergeBlocks, OpenFOAMReader,
                             Render,
                             SaveScreenshot, Show, Text)


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    case = os.path.abspath(sys.argv[1])
    foam = os.path.join(case, 'case.foam')
    if not os.path.exists(foam):
        open(foam, 'w').close()
    def cloud(name, arrays):               # one cloud as a point set with vertex cells
        reader = OpenFOAMReader(FileName=foam)
        reader.SkipZeroTime = 0
        reader.UpdatePipelineInformation()
        reader.MeshRegions = ['lagrangian/' + name]
        reader.UpdatePipelineInformation()
        reader.LagrangianArrays = arrays
        return reader, MergeBlocks(Input=reader)

    reader, merged = cloud('soil', ['epsilonP'])
    _, walls = cloud('walls', [])
    times = list(reader.TimestepValues)
    view = GetActiveViewOrCreate('RenderView')
    view.ViewSize = [1600, 560]
    view.OrientationAxesVisibility = 0
    view.Background = [1, 1, 1]
    try:
        view.UseColorPaletteForBackground = 0
    except AttributeError:
        pass
    view.ViewTime = times[-1]
    shown = Show(merged, view)
    shown.SetRepresentationType('Points')
    shown.PointSize = 3
    Render(view)                            # the data must be there before it can be coloured
    ColorBy(shown, ('POINTS', 'epsilonP'))
    lut = GetColorTransferFunction('epsilonP')
    lut.ApplyPreset('Rainbow Uniform', True)
    lut.RescaleTransferFunction(0.0, 0.5)
    lut.AutomaticRescaleRangeMode = 'Never'
    wall_shown = Show(walls, view)
    wall_shown.SetRepresentationType('Points')
    wall_shown.PointSize = 2
    wall_shown.AmbientColor = wall_shown.DiffuseColor = [0.55, 0.55, 0.55]
    shown.SetScalarBarVisibility(view, True)
    bar = GetScalarBar(lut, view)
    bar.Title, bar.ComponentTitle = 'epsilonP', ''
    bar.TitleColor = bar.LabelColor = [0, 0, 0]
    bar.WindowLocation = 'Any Location'
    bar.Position = [0.04, 0.45]
    label = Text()
    label_shown = Show(label, view)
    label_shown.Color = [0, 0, 0]
    label_shown.FontSize = 14
    label_shown.WindowLocation = 'Upper Center'
    for arg in sys.argv[2:]:
        t = float(arg)
        match = [s for s in times if abs(s - t) <= 1e-6 * max(1.0, abs(t))]
        if not match:
            print('%s: no time %s written (it has %s): no picture' % (case, arg, ' '.join('%g' % s for s in times)))
            continue
        view.ViewTime = match[0]
        label.Text = 't = %g s: plastic strain epsilonP (0 to 0.5)' % match[0]
        merged.UpdatePipeline(match[0])
        (x0, x1, y0, y1, _, _) = merged.GetDataInformation().GetBounds()
        view.CameraPosition, view.CameraFocalPoint, view.CameraViewUp = [0, 0, 1], [0, 0, 0], [0, 1, 0]
        view.CameraParallelProjection = 1
        view.ResetCamera()                  # centred on the data, the clipping range set
        view.CameraParallelScale = 0.55 * max(y1 - y0, (x1 - x0) * 560 / 1600)
        Render(view)
        out = os.path.join(case, 'validation', 'slope_%s.png' % arg)
        os.makedirs(os.path.dirname(out), exist_ok=True)
        SaveScreenshot(out, view, ImageResolution=[1600, 560])
        print('wrote %s' % out)


if __name__ == '__main__':
    main()
