#!/usr/bin/env python3
"""Writes hollow_sphere.glb: the shared models' sphere (radius 0.35, centred at the origin) as
the part 'outer', and a copy of it at half the size, wound inward, as the part 'cavity' (a
boundary representation winds a cavity's wall towards the void). Its solid is the shell
between them, 7/8 of the sphere's volume.

Usage: python3 examples/models/make_hollow_sphere.py  (reads ../shared/models/sphere.stl)
"""
import json
import struct
from pathlib import Path

import numpy as np

here = Path(__file__).resolve().parent
stl = (here / '../../../shared/models/sphere.stl').read_bytes()
count = int.from_bytes(stl[80:84], 'little')
record = np.dtype([('normal', '<f4', 3), ('corners', '<f4', (3, 3)), ('attribute', '<u2')])
corners = np.frombuffer(stl[84:84 + 50 * count], dtype=record)['corners'].reshape(-1, 3)
positions, indices = np.unique(corners, axis=0, return_inverse=True)
triangles = indices.reshape(-1, 3).astype('<u4')

parts = [('outer', positions, triangles),
         ('cavity', positions * np.float32(0.5), triangles[:, ::-1].copy())]
binary = b''
views, accessors, meshes, nodes = [], [], [], []
for name, p, t in parts:
    p = np.ascontiguousarray(p, dtype='<f4')
    for data, kind in ((p, 'VEC3'), (t, 'SCALAR')):
        views.append({'buffer': 0, 'byteOffset': len(binary), 'byteLength': data.nbytes})
        accessor = {'bufferView': len(views) - 1, 'count': int(data.size // (3 if kind == 'VEC3' else 1)),
                    'type': kind, 'componentType': 5126 if kind == 'VEC3' else 5125}
        if kind == 'VEC3':
            accessor.update(min=p.min(0).tolist(), max=p.max(0).tolist())
        accessors.append(accessor)
        binary += data.tobytes()
    meshes.append({'name': name, 'primitives': [{'attributes': {'POSITION': len(accessors) - 2},
                                                 'indices': len(accessors) - 1}]})
    nodes.append({'name': name, 'mesh': len(meshes) - 1})
document = {'asset': {'version': '2.0', 'generator': 'examples/models/make_hollow_sphere.py'},
            'scene': 0, 'scenes': [{'nodes': list(range(len(nodes)))}], 'nodes': nodes,
            'meshes': meshes, 'accessors': accessors, 'bufferViews': views,
            'buffers': [{'byteLength': len(binary)}]}
text = json.dumps(document, separators=(',', ':')).encode()
text += b' ' * (-len(text) % 4)
glb = (struct.pack('<III', 0x46546C67, 2, 12 + 8 + len(text) + 8 + len(binary))
       + struct.pack('<II', len(text), 0x4E4F534A) + text
       + struct.pack('<II', len(binary), 0x004E4942) + binary)
(here / 'hollow_sphere.glb').write_bytes(glb)
