// Floor marking of furnished_test_turn.yaml (its include_sdl): a yellow lane line 0.08 m wide,
// 0.35 m inside the left wall (y = +0.81..+0.89) along the first corridor; a thin box 1-3 mm above the
// floor. World ENU (x, y, z) is written as POV-Ray's <x, z, y> (fisheye_render/sdl.py).
#declare T_mk_yellow = texture { pigment { rgb <0.900, 0.720, 0.080> } finish { F_matte } }
box { <0.3000, 0.0010, 0.8100>, <5.6000, 0.0030, 0.8900> texture { T_mk_yellow } }
