#!/usr/bin/env python3
"""Draw one scalar field of 2D pfem VTU files on their triangles, to a PNG.

Reads VTU files, ascii or zlib-compressed binary (UnstructuredGrid: <Points>, <Cells> with
connectivity/offsets/types, PointData and CellData arrays) as pfem writes
them, and writes one PNG: one subplot per file, side by side, with a shared
colour scale and one colour bar labelled with the field name.

    /usr/bin/python3 scripts/plot_vtu_field.py \\
        results/notched_beam_pfem/notched_beam_pfem_00010.vtu --field damage --range 0,1 \\
        --warp 200 -o crack.png
    /usr/bin/python3 scripts/plot_vtu_field.py results/notched_beam_fem/notched_beam_fem_00010.vtu \\
        results/notched_beam_pfem/notched_beam_pfem_00010.vtu --titles FEM,PFEM --field damage \\
        --range 0,1 --xlim 0.55,0.8 --ylim 0,0.31 -o crack_fem_pfem.png

Cells: triangles (VTK type 5) are drawn; quads (9), pixels (8) and polygons
(7) are split into triangles, quadratic triangles/quads (22, 23) use their
corner nodes; vertices (1, 2: pfem's free particles), lines (3, 4) and 3D
cells are skipped (--show-free draws the free particles as dots).

Deformation: pfem writes the CURRENT particle positions as <Points>
(x = X + u, with u the "displacement" PointData), so by default the body is
drawn as it is. --warp F draws X + F * u with X = x - u, i.e. the
displacement scaled F times (--warp 1 is the current shape, --warp 0 the
reference one). For files whose <Points> are the reference positions, add
--reference-points: then --warp F draws x + F * u.

Options:
    --field NAME          PointData (or CellData) array (default damage);
                          NAME:i takes component i of a vector array,
                          NAME:mag its magnitude (e.g. displacement:1)
    -o, --output FILE     PNG to write (default field.png)
    --range lo,hi         colour scale (default: min,max over all files;
                          write --range=-1,1 when lo is negative)
    --shading gouraud|flat  gouraud: interpolated point values (default);
                          flat: one colour per triangle, the mean of its
                          point values (CellData fields are always flat)
    --warp F              draw the displacement scaled F times (see above)
    --reference-points    <Points> hold reference, not current, positions
    --titles a,b,...      subplot titles (default: the file names)
    --xlim lo,hi / --ylim lo,hi   zoom (model units, m)
    --cmap NAME           matplotlib colour map (default viridis)
    --edges               draw the triangle edges
    --show-free           draw free particles (vertex cells) as dots
    --columns N           subplots per row (default: all in one row)
    --width W             figure width in inches (default 6 per subplot,
                          at most 18)
    --title TEXT          figure title
    --dpi N               PNG resolution (default 150)

Pure numpy + matplotlib; the XML is parsed with xml.etree.ElementTree,
binary arrays decoded with base64 and zlib.
Exits with status 1 and a message if a file cannot be read or lacks the
field.
"""

import pfem_python  # noqa: E402  (first: the interpreter)

pfem_python.require('numpy', 'matplotlib')

import argparse
import os
import sys
import xml.etree.ElementTree as ET

import numpy as np


def fail(message):
    sys.exit("plot_vtu_field.py: error: " + message)


def warn(message):
    print("plot_vtu_field.py: warning: " + message, file=sys.stderr)


NUMPY_TYPE = {"Float32": float, "Float64": float, "Int8": np.int64,
              "Int16": np.int64, "Int32": np.int64, "Int64": np.int64,
              "UInt8": np.int64, "UInt16": np.int64, "UInt32": np.int64,
              "UInt64": np.int64}


VTK_DTYPE = {"Float32": "<f4", "Float64": "<f8", "Int8": "<i1",
             "Int16": "<i2", "Int32": "<i4", "Int64": "<i8", "UInt8": "<u1",
             "UInt16": "<u2", "UInt32": "<u4", "UInt64": "<u8"}


def decode_binary(da, path, file_attributes):
    """The values of a format="binary" DataArray as pfem writes them (and
    VTK with a zlib compressor): base64 of a header (blocks, block size,
    last block size, the compressed size of each block) followed by base64
    of the zlib-compressed blocks."""
    import base64
    import zlib
    name = da.get("Name", "Points")
    if file_attributes.get("compressor") != "vtkZLibDataCompressor":
        fail("'%s': DataArray '%s' is binary without zlib compression; only "
             "pfem's (zlib-compressed) binary and ascii are read"
             % (path, name))
    order = "<" if file_attributes.get("byte_order",
                                       "LittleEndian") == "LittleEndian" else ">"
    word = 8 if file_attributes.get("header_type") == "UInt64" else 4
    header_format = order + ("Q" if word == 8 else "I")
    text = "".join((da.text or "").split())
    try:
        # the header is encoded on its own: its length in base64 is known
        # once the number of blocks (its first word) is
        first = base64.b64decode(text[:4 * ((3 * word + 2) // 3)])
        n_blocks = np.frombuffer(first[:word], dtype=header_format)[0]
        header_bytes = (3 + int(n_blocks)) * word
        header_chars = 4 * ((header_bytes + 2) // 3)
        header = np.frombuffer(base64.b64decode(text[:header_chars])[:header_bytes],
                               dtype=header_format)
        data = base64.b64decode(text[header_chars:])
        sizes = header[3:]
        raw, at = [], 0
        for size in sizes:
            raw.append(zlib.decompress(data[at:at + int(size)]))
            at += int(size)
    except (ValueError, zlib.error) as e:
        fail("'%s': DataArray '%s' cannot be decoded: %s" % (path, name, e))
    dtype = np.dtype(VTK_DTYPE.get(da.get("type", "Float64"), "<f8"))
    return np.frombuffer(b"".join(raw), dtype=dtype.newbyteorder(order))


def read_array(da, path, file_attributes=None):
    """DataArray element -> 2D numpy array (n, components)."""
    fmt = da.get("format", "ascii")
    name = da.get("Name", "Points")
    ncomp = int(da.get("NumberOfComponents", "1"))
    dtype = NUMPY_TYPE.get(da.get("type", "Float64"), float)
    if fmt == "binary":
        values = decode_binary(da, path, file_attributes or {}).astype(float)
    elif fmt != "ascii":
        fail("'%s': DataArray '%s' is %s; ascii and binary are read, not "
             "appended data" % (path, name, fmt))
    else:
        text = da.text or ""
        try:
            values = np.array(text.split(), dtype=float)
        except ValueError as e:
            fail("'%s': DataArray '%s' is not numeric: %s" % (path, name, e))
    if values.size % ncomp:
        fail("'%s': DataArray '%s' has %d values, not a multiple of %d"
             % (path, name, values.size, ncomp))
    values = values.reshape(-1, ncomp)
    return values.astype(dtype) if dtype is not float else values


def read_vtu(path):
    """Return dict with points (n,3), cells (list of (type, node array)),
    point_data / cell_data (name -> (n, ncomp) arrays)."""
    try:
        root = ET.parse(path).getroot()
    except OSError as e:
        fail("cannot read '%s': %s" % (path, e.strerror or e))
    except ET.ParseError as e:
        fail("'%s' is not valid XML (not a VTU file, or one still being written?): %s" % (path, e))
    grid = root.find("UnstructuredGrid")
    if root.tag != "VTKFile" or grid is None:
        fail("'%s' is not a VTK UnstructuredGrid file" % path)
    pieces = grid.findall("Piece")
    if not pieces:
        fail("'%s' has no <Piece>" % path)
    if len(pieces) > 1:
        warn("'%s': %d pieces, only the first is drawn" % (path, len(pieces)))
    piece = pieces[0]
    pts = piece.find("Points/DataArray")
    if pts is None:
        fail("'%s' has no <Points>" % path)
    points = read_array(pts, path, root.attrib)
    if points.shape[1] < 3:
        points = np.hstack([points, np.zeros((len(points), 3 - points.shape[1]))])
    cells = {}
    for da in piece.findall("Cells/DataArray"):
        cells[da.get("Name")] = read_array(da, path, root.attrib).ravel().astype(np.int64)
    for key in ("connectivity", "offsets", "types"):
        if key not in cells:
            fail("'%s': <Cells> has no '%s' array" % (path, key))
    point_data, cell_data = {}, {}
    for section, store in (("PointData", point_data), ("CellData", cell_data)):
        for da in piece.findall(section + "/DataArray"):
            store[da.get("Name")] = da          # parsed on demand
    return {"path": path, "attributes": root.attrib, "points": points, "conn": cells["connectivity"],
            "offsets": cells["offsets"], "types": cells["types"],
            "point_data": point_data, "cell_data": cell_data}


def triangulate(vtu):
    """Triangles (m,3) from the cells, the index of each triangle's cell,
    and the indices of free (vertex) points."""
    conn, offsets, types = vtu["conn"], vtu["offsets"], vtu["types"]
    if len(offsets) != len(types):
        fail("'%s': %d offsets for %d cell types"
             % (vtu["path"], len(offsets), len(types)))
    starts = np.concatenate([[0], offsets[:-1]])
    tris, owner, free = [], [], []
    skipped = {}
    fast = types == 5
    if fast.any():
        idx = starts[fast][:, None] + np.arange(3)[None, :]
        tris.append(conn[idx])
        owner.append(np.nonzero(fast)[0])
    for c in np.nonzero(~fast)[0]:
        t = int(types[c])
        nodes = conn[starts[c]:offsets[c]]
        if t in (1, 2):                      # vertex, poly-vertex
            free.extend(nodes.tolist())
            continue
        if t == 9 or t == 23:                # quad, quadratic quad
            ring = nodes[:4]
        elif t == 8:                         # pixel: 0 1 3 2 is the ring
            ring = nodes[[0, 1, 3, 2]]
        elif t == 7:                         # polygon
            ring = nodes
        elif t == 22:                        # quadratic triangle
            ring = nodes[:3]
        else:                                # lines, 3D cells, ...
            skipped[t] = skipped.get(t, 0) + 1
            continue
        fan = np.array([[ring[0], ring[k], ring[k + 1]]
                        for k in range(1, len(ring) - 1)], dtype=np.int64)
        if len(fan):
            tris.append(fan)
            owner.append(np.full(len(fan), c))
    if skipped:
        warn("'%s': skipped cells of VTK type(s) %s"
             % (vtu["path"], ", ".join("%d (x%d)" % kv
                                       for kv in sorted(skipped.items()))))
    if not tris:
        fail("'%s' has no triangles (or other 2D cells) to draw"
             % vtu["path"])
    return (np.vstack(tris), np.concatenate(owner),
            np.unique(np.array(free, dtype=np.int64)))


def field_values(vtu, spec):
    """(values, where) with where 'point' or 'cell'; spec NAME[:i|:mag]."""
    name, _, comp = spec.partition(":")
    for where, store in (("point", vtu["point_data"]),
                         ("cell", vtu["cell_data"])):
        if name in store:
            arr = store[name]
            if isinstance(arr, ET.Element):
                arr = store[name] = read_array(arr, vtu["path"], vtu["attributes"])
            arr = arr.astype(float)
            break
    else:
        fail("'%s' has no array '%s' (PointData: %s; CellData: %s)"
             % (vtu["path"], name, ", ".join(vtu["point_data"]),
                ", ".join(vtu["cell_data"])))
    if comp == "":
        if arr.shape[1] != 1:
            fail("'%s': '%s' has %d components; use %s:0, %s:1, ... or "
                 "%s:mag" % (vtu["path"], name, arr.shape[1], name, name,
                             name))
        return arr[:, 0], where
    if comp == "mag":
        return np.linalg.norm(arr, axis=1), where
    try:
        k = int(comp)
        return arr[:, k], where
    except (ValueError, IndexError):
        fail("bad component '%s' of '%s' (%d components)"
             % (comp, name, arr.shape[1]))


def parse_pair(text, what):
    try:
        lo, hi = (float(x) for x in text.split(","))
    except ValueError:
        fail("%s must be 'lo,hi', got '%s'" % (what, text))
    return lo, hi


def main():
    ap = argparse.ArgumentParser(
        description="Draw a scalar field of 2D VTU files on their triangles "
                    "(several files side by side, shared colour scale).")
    ap.add_argument("vtu", nargs="+", help="ASCII .vtu files")
    ap.add_argument("--field", default="damage",
                    help="PointData/CellData array, NAME, NAME:i or NAME:mag")
    ap.add_argument("-o", "--output", default="field.png")
    ap.add_argument("--range", metavar="LO,HI", help="colour scale limits")
    ap.add_argument("--shading", choices=("gouraud", "flat"),
                    default="gouraud")
    ap.add_argument("--warp", type=float, metavar="F",
                    help="draw the displacement scaled F times")
    ap.add_argument("--reference-points", action="store_true",
                    help="<Points> are reference positions (pfem: current)")
    ap.add_argument("--titles", help="comma-separated subplot titles")
    ap.add_argument("--xlim", metavar="LO,HI")
    ap.add_argument("--ylim", metavar="LO,HI")
    ap.add_argument("--cmap", default="viridis")
    ap.add_argument("--edges", action="store_true",
                    help="draw the triangle edges")
    ap.add_argument("--show-free", action="store_true",
                    help="draw free particles (vertex cells) as dots")
    ap.add_argument("--columns", type=int, help="subplots per row")
    ap.add_argument("--width", type=float, help="figure width in inches")
    ap.add_argument("--title", help="figure title")
    ap.add_argument("--dpi", type=int, default=150)
    args = ap.parse_args()

    titles = [os.path.basename(p) for p in args.vtu]
    if args.titles is not None:
        given = args.titles.split(",")
        if len(given) != len(args.vtu):
            fail("--titles has %d entries for %d files"
                 % (len(given), len(args.vtu)))
        titles = given
    xlim = parse_pair(args.xlim, "--xlim") if args.xlim else None
    ylim = parse_pair(args.ylim, "--ylim") if args.ylim else None

    panels = []
    for path in args.vtu:
        vtu = read_vtu(path)
        tris, owner, free = triangulate(vtu)
        xy = vtu["points"][:, :2].copy()
        if args.warp is not None:
            u, _ = field_values(vtu, "displacement:0")
            v, _ = field_values(vtu, "displacement:1")
            disp = np.column_stack([u, v])
            base = xy if args.reference_points else xy - disp
            xy = base + args.warp * disp
        values, where = field_values(vtu, args.field)
        npts, ncells = len(xy), len(vtu["types"])
        if where == "point" and len(values) != npts:
            fail("'%s': '%s' has %d values for %d points"
                 % (path, args.field, len(values), npts))
        if where == "cell" and len(values) != ncells:
            fail("'%s': '%s' has %d values for %d cells"
                 % (path, args.field, len(values), ncells))
        if tris.max() >= npts or tris.min() < 0:
            fail("'%s': connectivity refers to a point that does not exist"
                 % path)
        if where == "cell":
            face = values[owner]
        elif args.shading == "flat":
            face = values[tris].mean(axis=1)
        else:
            face = None
        shown = values[tris].ravel() if where == "point" else face
        # extent of what is drawn (free particles far away do not count
        # unless they are drawn)
        used = np.unique(tris.ravel())
        if args.show_free and len(free):
            used = np.union1d(used, free)
        box = (xy[used, 0].min(), xy[used, 0].max(),
               xy[used, 1].min(), xy[used, 1].max())
        panels.append((xy, tris, values, face, free, shown, box))

    if args.range:
        vmin, vmax = parse_pair(args.range, "--range")
    else:
        allv = np.concatenate([p[5] for p in panels])
        allv = allv[np.isfinite(allv)]
        vmin, vmax = (float(allv.min()), float(allv.max())) if allv.size \
            else (0.0, 1.0)
        if vmin == vmax:
            vmin, vmax = vmin - 0.5, vmax + 0.5

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import matplotlib.tri as mtri

    n = len(panels)
    ncol = max(1, min(args.columns or n, n))
    nrow = (n + ncol - 1) // ncol
    # panel shape from the drawn extent, so that equal aspect fills it
    spans, limits = [], []
    for *_, (bx0, bx1, by0, by1) in panels:
        mx, my = 0.03 * (bx1 - bx0), 0.03 * (by1 - by0)
        x0, x1 = xlim if xlim else (bx0 - mx, bx1 + mx)
        y0, y1 = ylim if ylim else (by0 - my, by1 + my)
        limits.append((x0, x1, y0, y1))
        spans.append(max(abs(y1 - y0), 1e-12) / max(abs(x1 - x0), 1e-12))
    ratio = min(max(max(spans), 0.15), 3.0)
    width = args.width or min(6.0 * ncol, 18.0)
    panel_w = 0.85 * width / ncol          # less the gaps and the colour bar
    height = nrow * (panel_w * ratio + 0.7) + 0.6 + (0.4 if args.title else 0)
    fig, axes = plt.subplots(nrow, ncol, figsize=(width + 1.0, height),
                             squeeze=False)
    mappable = None
    for k, (xy, tris, values, face, free, _, _) in enumerate(panels):
        ax = axes[k // ncol][k % ncol]
        tri = mtri.Triangulation(xy[:, 0], xy[:, 1], tris)
        if face is None:
            m = ax.tripcolor(tri, values, shading="gouraud", cmap=args.cmap,
                             vmin=vmin, vmax=vmax)
        else:
            m = ax.tripcolor(tri, facecolors=face, shading="flat",
                             cmap=args.cmap, vmin=vmin, vmax=vmax,
                             edgecolors="none")
        mappable = mappable or m
        if args.edges:
            ax.triplot(tri, color="k", lw=0.15, alpha=0.5)
        if args.show_free and len(free):
            ax.plot(xy[free, 0], xy[free, 1], ".", color="r", ms=2)
        ax.set_aspect("equal")
        ax.set_xlim(*limits[k][:2])
        ax.set_ylim(*limits[k][2:])
        title = titles[k]
        if args.warp is not None:
            title += "  (displacement x %g)" % args.warp
        ax.set_title(title, fontsize="medium")
        ax.set_xlabel("x [m]")
        if k % ncol == 0:
            ax.set_ylabel("y [m]")
    for k in range(n, nrow * ncol):
        axes[k // ncol][k % ncol].set_visible(False)
    fig.colorbar(mappable, ax=axes.ravel().tolist(), label=args.field,
                 shrink=0.9, pad=0.02)
    if args.title:
        fig.suptitle(args.title)
    try:
        fig.savefig(args.output, dpi=args.dpi, bbox_inches="tight")
    except OSError as e:
        fail("cannot write '%s': %s" % (args.output, e.strerror or e))


if __name__ == "__main__":
    main()
