"""The JSBSim side of uavta's --sim jsbsim: one JSBSim flight dynamics model per vehicle.

JSON lines on stdin, one answer line each on stdout (nothing else is printed there):
  {"op": "origin", "lat": deg, "lon": deg}                 -> {"ok": true}
  {"op": "add", "id": ID, "aircraft": NAME, "x": m, "y": m,
   "height": m, "heading": rad, "speed": m/s}              -> {"ok": true, "dt": s}
  {"op": "step", "id": ID, "dt": s, "course": rad,
   "speed": m/s, "height": m}                              -> {"x": m, "y": m, "height": m,
                                                               "heading": rad, "speed": m/s}
  {"op": "remove", "id": ID}                               -> {"ok": true}
  {"op": "wind", "east": m/s, "north": m/s}                -> {"ok": true}
  {"op": "quit"}                                           -> (exits)
Positions are the scenario's local metres (x east, y north) about the origin, headings radians
counter-clockwise from east; the speed of a step is the true airspeed to hold, the speed and heading
answered are over the ground (the track); the wind is the air's motion, for every aircraft, those
added later too; an error is {"error": text}. The guidance
(which course and speed to fly) is uavta's; this side holds them: the aircraft's own autopilot
holds the heading and the altitude (the c172x's ap/heading_hold and ap/altitude_hold), and a PI
loop on the throttle, here, the true airspeed (the c172x's autopilot has no airspeed channel).
"""
import json
import math
import os
import sys

# the answers go to the stdout this process was given; JSBSim's own messages (its C++ standard
# output) go to standard error, so that they never break a line of the protocol
OUT = os.fdopen(os.dup(1), "w")
os.dup2(2, 1)


def answer(m):
    OUT.write(json.dumps(m) + "\n")
    OUT.flush()


try:
    import jsbsim
except ImportError as e:
    answer({"error": "the Python package jsbsim is not installed for %s: %s" % (sys.executable, e)})
    sys.exit(0)

FT = 0.3048
KT = 1852.0 / 3600.0
R_EARTH = 6371000.0

origin = {"lat": 0.0, "lon": 0.0}
wind = {"east": 0.0, "north": 0.0}
fdms = {}
# the throttle's PI loop on the true airspeed, per vehicle: its integral
throttle_i = {}
KP, KI, TRIM = 0.08, 0.02, 0.55


def to_geo(x, y):
    lat = origin["lat"] + math.degrees(y / R_EARTH)
    lon = origin["lon"] + math.degrees(x / (R_EARTH * math.cos(math.radians(origin["lat"]))))
    return lat, lon


def to_local(lat, lon):
    y = math.radians(lat - origin["lat"]) * R_EARTH
    x = math.radians(lon - origin["lon"]) * R_EARTH * math.cos(math.radians(origin["lat"]))
    return x, y


def psi_deg(heading):
    """Radians counter-clockwise from east to degrees clockwise from north, in [0, 360)."""
    return (90.0 - math.degrees(heading)) % 360.0


def add(m):
    fdm = jsbsim.FGFDMExec(jsbsim.get_default_root_dir())
    fdm.set_debug_level(0)
    if not fdm.load_model(m["aircraft"]):
        raise ValueError("JSBSim has no aircraft %r" % m["aircraft"])
    lat, lon = to_geo(m["x"], m["y"])
    fdm["ic/lat-geod-deg"] = lat
    fdm["ic/long-gc-deg"] = lon
    fdm["ic/h-sl-ft"] = m["height"] / FT
    fdm["ic/psi-true-deg"] = psi_deg(m["heading"])
    fdm["ic/vc-kts"] = m["speed"] / KT
    fdm.run_ic()
    blow(fdm)   # after the initial conditions, which reset the atmosphere's wind
    fdm["propulsion/set-running"] = -1
    fdm["fcs/mixture-cmd-norm"] = 0.87
    fdm["fcs/throttle-cmd-norm"] = 0.8
    fdm["ap/altitude_setpoint"] = m["height"] / FT
    fdm["ap/altitude_hold"] = 1
    fdm["ap/heading_setpoint"] = psi_deg(m["heading"])
    fdm["ap/heading_hold"] = 1
    fdms[m["id"]] = fdm
    throttle_i[m["id"]] = 0.0
    return {"ok": True, "dt": fdm.get_delta_t()}


def blow(fdm):
    """The wind, as the air's motion in feet per second (north, east, down)."""
    fdm["atmosphere/wind-north-fps"] = wind["north"] / FT
    fdm["atmosphere/wind-east-fps"] = wind["east"] / FT
    fdm["atmosphere/wind-down-fps"] = 0.0


def hold_speed(vid, fdm, speed, dt):
    """One frame of the throttle's PI loop toward {speed} m/s of true airspeed (anti-windup: the integral stops at the stops)."""
    e = speed - fdm["velocities/vt-fps"] * FT
    u = TRIM + KP * e + KI * throttle_i[vid]
    if 0.0 < u < 1.0 or u <= 0.0 < e or u >= 1.0 > e:
        throttle_i[vid] += e * dt
    fdm["fcs/throttle-cmd-norm"] = min(1.0, max(0.0, u))


def step(m):
    fdm = fdms[m["id"]]
    fdm["ap/heading_setpoint"] = psi_deg(m["course"])
    fdm["ap/altitude_setpoint"] = m["height"] / FT
    frames = max(1, int(round(m["dt"] / fdm.get_delta_t())))
    for _ in range(frames):
        hold_speed(m["id"], fdm, m["speed"], fdm.get_delta_t())
        if not fdm.run():
            raise RuntimeError("JSBSim stopped flying %s" % m["id"])
    x, y = to_local(fdm["position/lat-geod-deg"], fdm["position/long-gc-deg"])
    ve = fdm["velocities/v-east-fps"] * FT
    vn = fdm["velocities/v-north-fps"] * FT
    return {"x": x, "y": y, "height": fdm["position/h-sl-ft"] * FT, "heading": math.atan2(vn, ve),
            "speed": math.hypot(ve, vn)}


def main():
    answer({"ready": jsbsim.__version__})
    for line in sys.stdin:
        try:
            m = json.loads(line)
            op = m.get("op")
            if op == "quit":
                return
            if op == "origin":
                origin["lat"], origin["lon"] = float(m["lat"]), float(m["lon"])
                out = {"ok": True}
            elif op == "add":
                out = add(m)
            elif op == "step":
                out = step(m)
            elif op == "wind":
                wind["east"], wind["north"] = float(m["east"]), float(m["north"])
                for f in fdms.values():
                    blow(f)
                out = {"ok": True}
            elif op == "remove":
                fdms.pop(m["id"], None)
                throttle_i.pop(m["id"], None)
                out = {"ok": True}
            else:
                out = {"error": "unknown op %r" % op}
        except Exception as e:  # every failure is an answer, so that the Java side never waits for one
            out = {"error": "%s: %s" % (type(e).__name__, e)}
        answer(out)


if __name__ == "__main__":
    main()
