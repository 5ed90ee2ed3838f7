# A ParaView picture of one frame of a collapse ([output] paraview = true): each grain drawn as its
# outline (outlines_<frame>.vtp) coloured by speed, the contacts as lines from grain to grain
# coloured by their normal force on a log scale (so that the weak contacts, most of a packing, show
# as well as the chains), metre axes, the time of the frame and both colour bars with their units.
# Run it with ParaView's pvbatch (Debian's paraview package; xvfb-run gives it a display on a
# machine without one):
#   xvfb-run -a pvbatch frame_picture.py DIR/paraview/collapse.pvd tau_0.60 OUT.png
# `cmake --install` puts it in share/granular_collapse/paraview/.
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

from paraview.simple import *

if len(sys.argv) != 4:
    sys.exit("usage: pvbatch frame_picture.py COLLAPSE.pvd FRAME OUT.png  (FRAME: tau_0.60, final, step_1200)")
pvd, frame, out = Path(sys.argv[1]), sys.argv[2], sys.argv[3]
# The frame's time, from the collection that lists it (the file names are read from the .pvd, not
# built from the arguments).
time_s = None
files = {}
for entry in ET.parse(pvd).getroot().iter('DataSet'):
    name = entry.get('file', '')
    for prefix in ('outlines_', 'contacts_'):
        if name == prefix + frame + '.vtp':
            files[prefix] = str(pvd.parent / name)
            time_s = float(entry.get('timestep'))
if len(files) != 2:
    sys.exit(f"{pvd}: no frame {frame!r} with outlines and contacts (the frames are listed in it)")

outlines = XMLPolyDataReader(FileName=[files['outlines_']])
contacts = XMLPolyDataReader(FileName=[files['contacts_']])
view = CreateView('RenderView')
view.UseColorPaletteForBackground = 0
view.Background = [1, 1, 1]
view.OrientationAxesVisibility = 0

g = Show(outlines, view)
g.Opacity = 0.45  # the contact lines on top read through the grains
ColorBy(g, ('CELLS', 'speed_m_s'))
speed = GetColorTransferFunction('speed_m_s')
speed.ApplyPreset('Viridis (matplotlib)', True)

c = Show(contacts, view)
c.LineWidth = 3.0
ColorBy(c, ('CELLS', 'fn_N'))
force = GetColorTransferFunction('fn_N')
force.ApplyPreset('Inferno (matplotlib)', True)
force.InvertTransferFunction()  # strong chains dark, weak ones pale but not white
fn = contacts.CellData['fn_N'].GetRange()
if fn[1] > 0:
    # Three decades below the strongest contact; a contact that pulls (a damped one parting) or
    # weaker shows at the pale end.
    force.AutomaticRescaleRangeMode = 'Never'
    force.RescaleTransferFunction(max(fn[1] * 1e-3, fn[0]), fn[1])
    force.MapControlPointsToLogSpace()
    force.UseLogScale = 1

for lut, title in ((speed, 'speed (m/s)'), (force, 'normal force (N)')):
    bar = GetScalarBar(lut, view)
    bar.Title = title
    bar.ComponentTitle = ''
    bar.TitleColor = bar.LabelColor = [0, 0, 0]
    bar.Visibility = 1
GetScalarBar(speed, view).WindowLocation = 'Upper Right Corner'
GetScalarBar(force, view).WindowLocation = 'Lower Right Corner'

axes = view.AxesGrid
axes.Visibility = 1
axes.XTitle, axes.YTitle = 'x (m)', 'y (m)'
axes.XTitleColor = axes.YTitleColor = axes.XLabelColor = axes.YLabelColor = [0, 0, 0]
axes.GridColor = [0.6, 0.6, 0.6]

label = Text(Text=f"t = {time_s:.4g} s  ({frame})")
shown = Show(label, view)
shown.Color = [0, 0, 0]
shown.WindowLocation = 'Upper Left Corner'

# The picture's shape from the grains' extent, so that the deposit fills it.
x0, x1, y0, y1, _, _ = outlines.GetDataInformation().GetBounds()
width = 1600
height = int(min(1200, max(400, width * 0.8 * (y1 - y0) / max(x1 - x0, 1e-30) + 160)))
view.ViewSize = [width, height]
view.InteractionMode = '2D'
view.ResetCamera()
view.CameraParallelScale = 0.62 * max(y1 - y0, (x1 - x0) * height / (0.8 * width))
SaveScreenshot(out, view, ImageResolution=[width, height])
