#!/usr/bin/env python3
"""Time MuJoCo's offscreen frame (MUJOCO_GL=osmesa) on whichever libOSMesa the
environment names (PYOPENGL_OSMESA_LIBRARY): c_tests/mujoco_scene.py's scene, the
camera of tests/mujoco.rs, steady frames after warm-up.

Usage: mujoco_frames.py WIDTH HEIGHT SHADOWSIZE OFFSAMPLES SHADOWS(0/1) [FRAMES]
Prints one line: the median, min and max wall-clock ms a frame (render() with
update_scene), then the median CPU ms a frame of the whole process (every thread: the
figure to compare on a machine others load).
"""

import os
import statistics
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "c_tests"))
import mujoco  # noqa: E402
import mujoco_scene  # noqa: E402


def main():
    w, h, shadowsize, samples, shadows = (int(a) for a in sys.argv[1:6])
    frames = int(sys.argv[6]) if len(sys.argv) > 6 else 30
    xml = mujoco_scene.SCENE.replace(
        'shadowsize="1024" offsamples="4"',
        'shadowsize="%d" offsamples="%d"' % (shadowsize, samples),
    ).replace('offwidth="640" offheight="480"', 'offwidth="%d" offheight="%d"' % (w, h))
    model = mujoco.MjModel.from_xml_string(xml)
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    camera = mujoco.MjvCamera()
    camera.lookat[:] = [0.0, -0.1, 0.3]
    camera.distance = 3.6
    camera.azimuth = 120.0
    camera.elevation = -28.0
    opt = mujoco.MjvOption()
    with mujoco.Renderer(model, h, w) as r:
        r.scene.flags[mujoco.mjtRndFlag.mjRND_SHADOW] = bool(shadows)
        times, cpu = [], []
        for i in range(frames + 5):
            t = time.perf_counter()
            c = time.process_time()
            r.update_scene(data, camera, opt)
            r.scene.flags[mujoco.mjtRndFlag.mjRND_SHADOW] = bool(shadows)
            r.render()
            if i >= 5:
                times.append((time.perf_counter() - t) * 1000)
                cpu.append((time.process_time() - c) * 1000)
    print(
        "%.2f %.2f %.2f %.2f"
        % (statistics.median(times), min(times), max(times), statistics.median(cpu))
    )


if __name__ == "__main__":
    main()
