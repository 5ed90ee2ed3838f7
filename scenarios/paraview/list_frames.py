# What ParaView reads from a collapse's collection ([output] paraview = true): how many times, and at
# each time the blocks with their points, cells and arrays. Run it with ParaView's pvpython:
#   pvpython list_frames.py DIR/paraview/collapse.pvd
# It exits 1 when some time does not hold exactly the three parts (grains, contacts, outlines).
import sys

from paraview.simple import PVDReader, servermanager

if len(sys.argv) != 2:
    sys.exit("usage: pvpython list_frames.py COLLAPSE.pvd")
reader = PVDReader(FileName=sys.argv[1])
reader.UpdatePipelineInformation()
times = list(reader.TimestepValues)
print(f"{sys.argv[1]}: {len(times)} times")
bad = 0
for t in times:
    reader.UpdatePipeline(t)
    data = servermanager.Fetch(reader)
    blocks = []
    for b in range(data.GetNumberOfBlocks()):
        block = data.GetBlock(b)
        while block is not None and block.IsA('vtkMultiBlockDataSet'):
            block = block.GetBlock(0) if block.GetNumberOfBlocks() == 1 else None
        blocks.append(block)
    if len(blocks) != 3 or any(x is None for x in blocks):
        bad += 1
    if t == times[0] or t == times[-1]:
        for b, block in enumerate(blocks):
            if block is None:
                print(f"  t = {t:.6g} s block {b}: not one PolyData")
                continue
            arrays = [block.GetPointData().GetArrayName(i) for i in range(block.GetPointData().GetNumberOfArrays())]
            arrays += [block.GetCellData().GetAbstractArray(i).GetName()
                       for i in range(block.GetCellData().GetNumberOfArrays())]
            print(f"  t = {t:.6g} s block {b}: {block.GetNumberOfPoints()} points, {block.GetNumberOfCells()} cells,"
                  f" {', '.join(arrays)}")
print(f"times without exactly three blocks: {bad}")
sys.exit(1 if bad else 0)
