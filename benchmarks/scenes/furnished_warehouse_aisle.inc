// Floor markings of furnished_warehouse_aisle.yaml (its include_sdl): thin flat boxes 1-3 mm above the
// floor. World ENU (x, y, z) is written as POV-Ray's <x, z, y> (src/fisheye_render/fisheye_render/sdl.py).
#declare T_mk_yellow = texture { pigment { rgb <0.900, 0.720, 0.080> } finish { F_matte } }
// yellow lane line 0.5 m inside the left wall (y = +0.9), round the turn 0.5 m inside the outer wall x = 38
box { <0.3000, 0.0010, 0.8600>, <37.5400, 0.0030, 0.9400> texture { T_mk_yellow } }
box { <37.4600, 0.0010, -19.7000>, <37.5400, 0.0030, 0.8600> texture { T_mk_yellow } }
// yellow lane line 0.5 m inside the right wall (y = -0.9), round the turn 0.5 m inside the inner wall x = 35.2
box { <0.3000, 0.0010, -0.9400>, <35.7400, 0.0030, -0.8600> texture { T_mk_yellow } }
box { <35.6600, 0.0010, -19.7000>, <35.7400, 0.0030, -0.9400> texture { T_mk_yellow } }
