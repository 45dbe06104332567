// Floor markings of furnished_factory_lanes.yaml (its include_sdl): thin flat boxes 1-3 mm above the
// floor. World ENU (x, y, z) is written as POV-Ray's <x, z, y> (src/fisheye_render/fisheye_render/sdl.py).
#declare T_mk_yellow = texture { pigment { rgb <0.900, 0.720, 0.080> } finish { F_matte } }
#declare T_mk_white = texture { pigment { rgb <0.920, 0.920, 0.900> } finish { F_matte } }
// yellow lane line 0.5 m inside the left wall (y = +0.95), round the turn
box { <0.3000, 0.0010, 0.9000>, <33.6500, 0.0030, 1.0000> texture { T_mk_yellow } }
box { <33.5500, 0.0010, 1.0000>, <33.6500, 0.0030, 21.7000> texture { T_mk_yellow } }
// yellow lane line 0.5 m inside the right wall (y = -0.95), round the turn
box { <0.3000, 0.0010, -1.0000>, <35.5500, 0.0030, -0.9000> texture { T_mk_yellow } }
box { <35.4500, 0.0010, -0.9000>, <35.5500, 0.0030, 21.7000> texture { T_mk_yellow } }
// dashed white centre guide (y = 0), corridor 0, 1 m on / 1 m off
box { <1.0000, 0.0010, -0.0400>, <2.0000, 0.0030, 0.0400> texture { T_mk_white } }
box { <3.0000, 0.0010, -0.0400>, <4.0000, 0.0030, 0.0400> texture { T_mk_white } }
box { <5.0000, 0.0010, -0.0400>, <6.0000, 0.0030, 0.0400> texture { T_mk_white } }
box { <7.0000, 0.0010, -0.0400>, <8.0000, 0.0030, 0.0400> texture { T_mk_white } }
box { <9.0000, 0.0010, -0.0400>, <10.0000, 0.0030, 0.0400> texture { T_mk_white } }
box { <11.0000, 0.0010, -0.0400>, <12.0000, 0.0030, 0.0400> texture { T_mk_white } }
box { <13.0000, 0.0010, -0.0400>, <14.0000, 0.0030, 0.0400> texture { T_mk_white } }
box { <15.0000, 0.0010, -0.0400>, <16.0000, 0.0030, 0.0400> texture { T_mk_white } }
box { <17.0000, 0.0010, -0.0400>, <18.0000, 0.0030, 0.0400> texture { T_mk_white } }
box { <19.0000, 0.0010, -0.0400>, <20.0000, 0.0030, 0.0400> texture { T_mk_white } }
box { <21.0000, 0.0010, -0.0400>, <22.0000, 0.0030, 0.0400> texture { T_mk_white } }
box { <23.0000, 0.0010, -0.0400>, <24.0000, 0.0030, 0.0400> texture { T_mk_white } }
box { <25.0000, 0.0010, -0.0400>, <26.0000, 0.0030, 0.0400> texture { T_mk_white } }
box { <27.0000, 0.0010, -0.0400>, <28.0000, 0.0030, 0.0400> texture { T_mk_white } }
box { <29.0000, 0.0010, -0.0400>, <30.0000, 0.0030, 0.0400> texture { T_mk_white } }
box { <31.0000, 0.0010, -0.0400>, <32.0000, 0.0030, 0.0400> texture { T_mk_white } }
// dashed white centre guide, corridor 1
box { <34.5100, 0.0010, 3.0000>, <34.5900, 0.0030, 4.0000> texture { T_mk_white } }
box { <34.5100, 0.0010, 5.0000>, <34.5900, 0.0030, 6.0000> texture { T_mk_white } }
box { <34.5100, 0.0010, 7.0000>, <34.5900, 0.0030, 8.0000> texture { T_mk_white } }
box { <34.5100, 0.0010, 9.0000>, <34.5900, 0.0030, 10.0000> texture { T_mk_white } }
box { <34.5100, 0.0010, 11.0000>, <34.5900, 0.0030, 12.0000> texture { T_mk_white } }
box { <34.5100, 0.0010, 13.0000>, <34.5900, 0.0030, 14.0000> texture { T_mk_white } }
box { <34.5100, 0.0010, 15.0000>, <34.5900, 0.0030, 16.0000> texture { T_mk_white } }
box { <34.5100, 0.0010, 17.0000>, <34.5900, 0.0030, 18.0000> texture { T_mk_white } }
box { <34.5100, 0.0010, 19.0000>, <34.5900, 0.0030, 20.0000> texture { T_mk_white } }
