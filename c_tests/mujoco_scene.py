#!/usr/bin/env python3
"""Render a small MuJoCo scene offscreen and write it as a binary PPM.

Usage: mujoco_scene.py OUT.ppm [WIDTH HEIGHT]

MuJoCo's renderer draws into a framebuffer object (ARB_framebuffer_object) with
vertex buffer objects, GL 1.5 fixed function: a checkered, reflective floor, boxes,
spheres and a capsule lit by a spot light that casts shadows (a depth texture
rendered into its own framebuffer object and compared with ARB_shadow), and a
multisampled main buffer resolved by glBlitFramebuffer. Which GL it reaches is up
to the environment: MUJOCO_GL=osmesa with PYOPENGL_OSMESA_LIBRARY naming the
libOSMesa to use (Mesa's, or softgl by that name).
"""

import sys

import mujoco

SCENE = """
<mujoco model="softgl">
  <visual>
    <global offwidth="640" offheight="480"/>
    <quality shadowsize="1024" offsamples="4"/>
    <headlight ambient="0.15 0.15 0.15" diffuse="0.3 0.3 0.3" specular="0 0 0"/>
  </visual>
  <asset>
    <texture name="grid" type="2d" builtin="checker" width="256" height="256"
             rgb1="0.2 0.3 0.4" rgb2="0.8 0.8 0.7" mark="edge" markrgb="0.1 0.1 0.1"/>
    <material name="floor" texture="grid" texrepeat="4 4" reflectance="0.2"/>
    <material name="shiny" rgba="0.8 0.3 0.2 1" specular="0.8" shininess="0.6"/>
  </asset>
  <worldbody>
    <light name="key" pos="1.5 -1.5 3" dir="-0.4 0.4 -1" castshadow="true"
           diffuse="0.8 0.8 0.8" specular="0.3 0.3 0.3" cutoff="60" exponent="2"/>
    <geom name="floor" type="plane" size="3 3 0.1" material="floor"/>
    <geom name="box1" type="box" pos="0 0 0.3" size="0.3 0.3 0.3" rgba="0.2 0.6 0.9 1"
          euler="0 0 30"/>
    <geom name="box2" type="box" pos="0.9 0.5 0.15" size="0.15 0.25 0.15"
          rgba="0.9 0.8 0.2 1"/>
    <geom name="ball1" type="sphere" pos="-0.8 0.3 0.35" size="0.35" material="shiny"/>
    <geom name="ball2" type="sphere" pos="0.5 -0.7 0.2" size="0.2" rgba="0.3 0.9 0.4 1"/>
    <geom name="pill" type="capsule" fromto="-0.6 -0.9 0.12 0.0 -1.2 0.12" size="0.12"
          rgba="0.7 0.4 0.9 1"/>
  </worldbody>
</mujoco>
"""


def main():
    out = sys.argv[1]
    width = int(sys.argv[2]) if len(sys.argv) > 2 else 320
    height = int(sys.argv[3]) if len(sys.argv) > 3 else 240
    model = mujoco.MjModel.from_xml_string(SCENE)
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    camera = mujoco.MjvCamera()
    camera.lookat[:] = [0.0, -0.1, 0.3]
    camera.distance = 3.6
    camera.azimuth = 120.0
    camera.elevation = -28.0
    with mujoco.Renderer(model, height, width) as renderer:
        renderer.update_scene(data, camera)
        # Shadows and reflection are on by default in the scene's render flags.
        pixels = renderer.render()
    h, w, _ = pixels.shape
    with open(out, "wb") as f:
        f.write(b"P6\n%d %d\n255\n" % (w, h))
        f.write(pixels.tobytes())


if __name__ == "__main__":
    main()
