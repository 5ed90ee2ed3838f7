# A ParaView picture of one frame of a collapse ([output] paraview = true): the grains as spheres of
# their radius coloured by speed (viridis), the contacts as lines shaded by their normal force
# (the stronger the whiter), the view of the frame's grains. Run it with ParaView's pvbatch (Debian's
# paraview package; xvfb-run gives it a display on a machine without one):
#   xvfb-run -a pvbatch scenarios/paraview/frame_picture.py DIR/paraview/grains_tau_0.60.vtp \
#       DIR/paraview/contacts_tau_0.60.vtp OUT.png
import sys
from paraview.simple import *
grains = XMLPolyDataReader(FileName=[sys.argv[1]])
contacts = XMLPolyDataReader(FileName=[sys.argv[2]])
view = CreateView('RenderView')
view.ViewSize = [1400, 560]
view.UseColorPaletteForBackground = 0
view.Background = [1, 1, 1]
view.OrientationAxesVisibility = 0
g = Show(grains, view)
g.SetRepresentationType('Point Gaussian')
g.ShaderPreset = 'Sphere'
g.ScaleByArray = 1
g.SetScaleArray = ['POINTS', 'radius_m']
g.ScaleTransferFunction.Points = [0.0, 0.0, 0.5, 0.0, 1.0, 1.0, 0.5, 0.0]
g.GaussianRadius = 1.0
ColorBy(g, ('POINTS', 'speed_m_s'))
g.LookupTable.ApplyPreset('Viridis (matplotlib)', True)
g.SetScalarBarVisibility(view, True)
for name in ('speed_m_s',):
    bar = GetScalarBar(GetColorTransferFunction(name), view)
    bar.TitleColor = bar.LabelColor = [0, 0, 0]
c = Show(contacts, view)
ColorBy(c, ('CELLS', 'fn_N'))
c.LookupTable.ApplyPreset('Grayscale', True)
c.LookupTable.InvertTransferFunction()
c.LineWidth = 2.0
c.SetScalarBarVisibility(view, True)
bar = GetScalarBar(GetColorTransferFunction('fn_N'), view)
bar.TitleColor = bar.LabelColor = [0, 0, 0]
view.InteractionMode = '2D'
view.ResetCamera()
SaveScreenshot(sys.argv[3], view, ImageResolution=[1400, 560])
