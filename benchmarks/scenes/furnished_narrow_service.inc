// Floor markings of furnished_narrow_service.yaml (its include_sdl): thin flat boxes 1-3 mm above the
// floor. World ENU (x, y, z) is written as POV-Ray's <x, z, y> (src/fisheye_render/fisheye_render/sdl.py).
#declare T_mk_yellow = texture { pigment { rgb <0.900, 0.720, 0.080> } finish { F_matte } }
// yellow lane line 0.25 m inside the left wall (y = +0.55), round the turn
box { <0.3000, 0.0010, 0.5250>, <27.7750, 0.0030, 0.5750> texture { T_mk_yellow } }
box { <27.7250, 0.0010, -17.7000>, <27.7750, 0.0030, 0.5250> texture { T_mk_yellow } }
// yellow lane line 0.25 m inside the right wall (y = -0.55), round the turn
box { <0.3000, 0.0010, -0.5750>, <26.6750, 0.0030, -0.5250> texture { T_mk_yellow } }
box { <26.6250, 0.0010, -17.7000>, <26.6750, 0.0030, -0.5750> texture { T_mk_yellow } }
