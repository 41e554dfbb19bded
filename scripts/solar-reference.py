#!/usr/bin/python3
"""Reference sun positions for San Francisco from PyEphem (XEphem's libastro,
VSOP87 theory, arcsecond accuracy), independent of MiniBay's NOAA-algorithm
code: the values TestMiniBaySolarPosition compares with (within 0.1 degree).
Usage: /usr/bin/python3 scripts/solar-reference.py   (Debian package python3-ephem)"""
import math

import ephem

# (label, UTC date and time): San Francisco City Hall, 37.7793 N, 122.4193 W.
CASES = [
    ("2019-06-12 08:00 PDT", "2019/6/12 15:00:00"),
    ("2018-12-21 12:00 PST", "2018/12/21 20:00:00"),
    ("2019-03-20 17:30 PDT", "2019/3/21 00:30:00"),
    ("2018-11-21 07:15 PST", "2018/11/21 15:15:00"),
]

observer = ephem.Observer()
observer.lat, observer.lon = "37.7793", "-122.4193"
observer.elevation = 0
observer.pressure = 1010.0  # refraction as NOAA's algorithm applies it (standard atmosphere)
observer.temp = 10.0
for label, utc in CASES:
    observer.date = utc
    sun = ephem.Sun(observer)
    print("%s (UTC %s): azimuth %.3f, elevation %.3f" % (
        label, utc, math.degrees(sun.az), math.degrees(sun.alt)))
