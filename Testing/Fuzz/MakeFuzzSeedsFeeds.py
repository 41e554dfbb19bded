#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Writes the fuzz seeds of Testing/Data/Fuzz/gtfs/ and map/: tiny GTFS feeds
(as a zip and as the target's "@@ name" folder text) and tiny GeoJSON layers
with the structure of BART's feed and OpenMapTiles' building, road and place
layers, none copied from data.

    python3 Testing/Fuzz/MakeFuzzSeedsFeeds.py
"""
import io
import json
import os
import zipfile

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, "..", "Data", "Fuzz")


def put(target, name, data):
    d = os.path.join(OUT, target)
    os.makedirs(d, exist_ok=True)
    with open(os.path.join(d, "seed-" + name), "wb") as f:
        f.write(data if isinstance(data, bytes) else data.encode())


FEED = {
    "agency.txt": "agency_id,agency_name,agency_url,agency_timezone\nT,Tiny Transit,http://example.org,America/Los_Angeles\n",
    "calendar.txt": "service_id,monday,tuesday,wednesday,thursday,friday,saturday,sunday,start_date,end_date\nWK,1,1,1,1,1,0,0,20240101,20241231\n",
    "calendar_dates.txt": "service_id,date,exception_type\nWK,20240305,1\nWK,20240704,2\n",
    "routes.txt": "route_id,route_short_name,route_long_name,route_type,route_color\nR1,Red,Red Line,1,ff0000\n",
    "stops.txt": "stop_id,stop_name,stop_lat,stop_lon\nA,Alpha,37.75,-122.45\nB,\"Beta, \"\"the\"\" middle\",37.75,-122.438636\nC,Gamma,37.75,-122.427272\n",
    "trips.txt": "route_id,service_id,trip_id,shape_id\nR1,WK,T1,S1\nR1,WK,T2,\n",
    "stop_times.txt": "trip_id,arrival_time,departure_time,stop_id,stop_sequence,shape_dist_traveled\nT1,08:00:00,08:00:00,A,1,0\nT1,08:04:00,08:04:30,B,2,1.0\nT1,08:08:00,08:08:00,C,3,2.0\nT2,23:58:00,23:58:00,C,1,\nT2,24:03:00,24:03:00,A,2,\n",
    "shapes.txt": "shape_id,shape_pt_lat,shape_pt_lon,shape_pt_sequence,shape_dist_traveled\nS1,37.75,-122.45,1,0\nS1,37.751,-122.44,2,0.9\nS1,37.75,-122.427272,3,2.0\n",
    "frequencies.txt": "trip_id,start_time,end_time,headway_secs,exact_times\nT1,07:00:00,09:00:00,900,0\n",
}


def folder_text(files):
    return "".join("@@ %s\n%s" % (n, body) for n, body in files.items())


def zipped(files):
    b = io.BytesIO()
    with zipfile.ZipFile(b, "w", zipfile.ZIP_DEFLATED) as z:
        for n, body in files.items():
            z.writestr(zipfile.ZipInfo(n, date_time=(2024, 1, 1, 0, 0, 0)), body)
    return b.getvalue()


put("gtfs", "feed.txt", folder_text(FEED))
put("gtfs", "feed.zip", zipped(FEED))
minimal = {k: FEED[k] for k in ("agency.txt", "calendar.txt", "routes.txt", "stops.txt", "trips.txt", "stop_times.txt")}
put("gtfs", "minimal.txt", folder_text(minimal))
crlf = {k: v.replace("\n", "\r\n") for k, v in minimal.items()}
crlf["stops.txt"] = "\ufeff" + crlf["stops.txt"]
put("gtfs", "crlf-bom.txt", folder_text(crlf))


def feature(geometry, **props):
    return {"type": "Feature", "properties": props, "geometry": geometry}


ring = [[-122.40, 37.79], [-122.399, 37.79], [-122.399, 37.791], [-122.40, 37.791], [-122.40, 37.79]]
hole = [[-122.3997, 37.7903], [-122.3993, 37.7903], [-122.3993, 37.7907], [-122.3997, 37.7903]]
buildings = {"type": "FeatureCollection", "features": [
    feature({"type": "Polygon", "coordinates": [ring, hole]}, render_height=42.0, render_min_height=0.0),
    feature({"type": "MultiPolygon", "coordinates": [[[[-122.41, 37.78], [-122.409, 37.78], [-122.409, 37.781], [-122.41, 37.78]]]]},
            render_height=3.66, render_min_height=0.0),
    feature({"type": "Polygon", "coordinates": [ring]}, render_height=60.0, render_min_height=20.0),
]}
put("map", "buildings.geojson", json.dumps(buildings))
roads = {"type": "FeatureCollection", "features": [
    feature({"type": "LineString", "coordinates": [[-122.42, 37.77], [-122.41, 37.775], [-122.40, 37.78]]}, **{"class": "primary", "brunnel": "bridge"}),
    feature({"type": "MultiLineString", "coordinates": [[[-122.43, 37.76], [-122.42, 37.76]]]}, **{"class": "rail"}),
]}
put("map", "roads.geojson", json.dumps(roads))
places = {"type": "FeatureCollection", "features": [
    feature({"type": "Point", "coordinates": [-122.4194, 37.7749]}, name="San Francisco", rank=1, **{"class": "city"}),
    feature({"type": "Point", "coordinates": [-122.4475, 37.7544]}, name="Twin Peaks", ele=282),
]}
put("map", "places.geojson", json.dumps(places))
