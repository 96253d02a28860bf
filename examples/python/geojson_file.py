"""Every feature of a GeoJSON file decomposed on its own, the parts written with the feature's id and
properties, as `alphadecomp batch shapes.geojson` writes parts.geojson (python3 geojson_file.py [IN [OUT]])."""
import json
import pathlib
import sys

import alphadecomp

source = sys.argv[1] if len(sys.argv) > 1 else pathlib.Path(__file__).with_name("buildings.geojson")
features = json.loads(pathlib.Path(source).read_text())["features"]
results = alphadecomp.decompose_many([f["geometry"] for f in features], on_error="return")  # threads
parts = []
for feature, result in zip(features, results):
    if isinstance(result, Exception):            # a failed feature is reported; the rest go on
        print(f"feature {feature.get('id')}: {result}")
    else:
        parts += result.to_geojson(properties=feature.get("properties"), id=feature.get("id"))["features"]
out = pathlib.Path(sys.argv[2] if len(sys.argv) > 2 else "parts.geojson")
out.write_text(json.dumps({"type": "FeatureCollection", "features": parts}))
print(f"{len(parts)} parts of {len(features)} features -> {out}")
