<mujoco model="atrium_floor">
  <!-- nodlab static world (held-out validation): an upper floor around a double-height atrium, about 26 m -->
  <!-- x 18 m, floor z = 0 (a 0.3 m slab), lower floor z = -3.6 seen through the void, roof z = 3.4. A -->
  <!-- U-shaped gallery (south, west, north; 2.3-2.6 m wide) with railings runs round the void, whose east -->
  <!-- edge is angled; a lobby with an angled facade closes the U. Ceilings 2.7 / 3.0 / 3.2 m and a 2.4 m -->
  <!-- bulkhead, a 45 degree chamfered corner, columns in the void. Offices S1-S3 open off the south -->
  <!-- gallery (S1 with two doors). Walls 0.15 m thick, doors 1.0 m x 2.1 m. -->
  <!-- Static geometry only; the vehicle is added by the simulator. -->
  <compiler angle="radian"/>

  <worldbody>
    <light name="light_atrium_floor_key" directional="true" castshadow="false" pos="0 0 20" dir="0.3 0.2 -1" diffuse="0.7 0.7 0.7" specular="0.1 0.1 0.1"/>
    <light name="light_atrium_floor_fill" directional="true" castshadow="false" pos="0 0 20" dir="-0.4 -0.3 -1" diffuse="0.3 0.3 0.3" specular="0.1 0.1 0.1"/>

    <!-- upper floor slab (top face z = 0, 0.3 m thick) around the atrium void; the void is the -->
    <!-- quadrilateral -->
    <!-- (-8, -4.5), (6, -4.5), (9, 4.5), (-8, 4.5): its east edge runs at 18.4 degrees to y -->
    <geom name="floor_slab_south" type="box" pos="2.475 -7.825 -0.15" size="13.025 3.325 0.15" rgba="0.32 0.30 0.28 1"/>
    <geom name="floor_slab_north" type="box" pos="2.475 5.875 -0.15" size="13.025 1.375 0.15" rgba="0.32 0.30 0.28 1"/>
    <geom name="floor_slab_west" type="box" pos="-9.275 0 -0.15" size="1.275 4.5 0.15" rgba="0.32 0.30 0.28 1"/>
    <geom name="floor_slab_east" type="box" pos="12.25 0 -0.15" size="3.25 4.5 0.15" rgba="0.32 0.30 0.28 1"/>
    <geom name="floor_slab_east_angled" type="box" pos="8.923 -0.4743 -0.15" size="4.7434 1.5 0.15" euler="0 0 1.249" rgba="0.32 0.30 0.28 1"/>
    <!-- lower floor (z = -3.6), seen through the void; roof deck (lower face z = 3.4) over everything: -->
    <!-- the atrium is 7.0 m clear from the lower floor, with three skylight beams -->
    <geom name="floor_lower_level" type="plane" pos="2.475 -1.95 -3.6" size="13.025 9.2 0.1" rgba="0.32 0.30 0.28 1"/>
    <geom name="roof" type="box" pos="2.475 -1.95 3.475" size="13.025 9.2 0.075" rgba="0.93 0.93 0.92 1"/>
    <geom name="skylight_beam_1" type="box" pos="-4 0 3.275" size="0.1 4.5 0.125" rgba="0.40 0.42 0.45 1"/>
    <geom name="skylight_beam_2" type="box" pos="0 0 3.275" size="0.1 4.5 0.125" rgba="0.40 0.42 0.45 1"/>
    <geom name="skylight_beam_3" type="box" pos="4 0 3.275" size="0.1 4.5 0.125" rgba="0.40 0.42 0.45 1"/>

    <!-- suspended ceilings: 2.7 m over the south and north galleries and offices, 3.0 m over the west -->
    <!-- gallery, -->
    <!-- 3.2 m over the lobby, a 2.4 m bulkhead along the north gallery; fascias close the steps and the -->
    <!-- void's edge -->
    <geom name="ceiling_south" type="box" pos="-2.2 -7.75 2.75" size="8.2 3.25 0.05" rgba="0.93 0.93 0.92 1"/>
    <geom name="ceiling_office_s3" type="box" pos="9.5 -9.05 2.75" size="3.5 1.95 0.05" rgba="0.93 0.93 0.92 1"/>
    <geom name="ceiling_west_gallery" type="box" pos="-9.2 0 3.05" size="1.2 4.5 0.05" rgba="0.93 0.93 0.92 1"/>
    <geom name="ceiling_north" type="box" pos="-0.7 5.8 2.75" size="9.7 1.3 0.05" rgba="0.93 0.93 0.92 1"/>
    <geom name="bulkhead_north_gallery" type="box" pos="-2 6.55 2.55" size="2 0.55 0.15" rgba="0.93 0.93 0.92 1"/>
    <geom name="ceiling_lobby_south" type="box" pos="10.75 -5.8 3.25" size="4.75 1.3 0.05" rgba="0.93 0.93 0.92 1"/>
    <geom name="ceiling_lobby_north" type="box" pos="12.25 5.8 3.25" size="3.25 1.3 0.05" rgba="0.93 0.93 0.92 1"/>
    <geom name="ceiling_lobby_east" type="box" pos="12.25 0 3.25" size="3.25 4.5 0.05" rgba="0.93 0.93 0.92 1"/>
    <geom name="ceiling_lobby_angled" type="box" pos="8.923 -0.4743 3.25" size="4.7434 1.5 0.05" euler="0 0 1.249" rgba="0.93 0.93 0.92 1"/>
    <geom name="fascia_south_lobby_step" type="box" pos="5.975 -5.8 2.95" size="0.025 1.3 0.25" rgba="0.93 0.93 0.92 1"/>
    <geom name="fascia_north_lobby_step" type="box" pos="9.025 5.8 2.95" size="0.025 1.3 0.25" rgba="0.93 0.93 0.92 1"/>
    <geom name="fascia_west_gallery_south_step" type="box" pos="-9.2 -4.525 2.85" size="1.2 0.025 0.15" rgba="0.93 0.93 0.92 1"/>
    <geom name="fascia_west_gallery_north_step" type="box" pos="-9.2 4.525 2.85" size="1.2 0.025 0.15" rgba="0.93 0.93 0.92 1"/>
    <geom name="fascia_void_south" type="box" pos="-1 -4.475 3.05" size="7 0.025 0.35" rgba="0.93 0.93 0.92 1"/>
    <geom name="fascia_void_west" type="box" pos="-7.975 0 3.2" size="0.025 4.45 0.2" rgba="0.93 0.93 0.92 1"/>
    <geom name="fascia_void_north" type="box" pos="0.5 4.475 3.05" size="8.5 0.025 0.35" rgba="0.93 0.93 0.92 1"/>
    <geom name="fascia_void_east" type="box" pos="7.4763 0.0079 3.3" size="4.7434 0.025 0.1" euler="0 0 1.249" rgba="0.93 0.93 0.92 1"/>

    <!-- outer walls 0.15 m thick (the facade 0.2 m), floor to roof: west wall to y 5.4, then a 45 degree -->
    <!-- chamfer -->
    <!-- to the north wall; the lobby's glazed facade runs from (13.0, -7.1) to (15.0, 7.1), 8 degrees -->
    <!-- off y -->
    <geom name="wall_outer_south" type="box" pos="1.3 -11.075 1.7" size="11.85 0.075 1.7" rgba="0.80 0.78 0.72 1"/>
    <geom name="wall_outer_west" type="box" pos="-10.475 -2.8 1.7" size="0.075 8.2 1.7" rgba="0.80 0.78 0.72 1"/>
    <geom name="wall_outer_chamfer_nw" type="box" pos="-9.603 6.303 1.7" size="1.3435 0.075 1.7" euler="0 0 0.7854" rgba="0.80 0.78 0.72 1"/>
    <geom name="wall_outer_north" type="box" pos="3.325 7.175 1.7" size="12.075 0.075 1.7" rgba="0.80 0.78 0.72 1"/>
    <geom name="facade_lobby" type="box" pos="14.099 -0.0139 1.7" size="7.4201 0.1 1.7" euler="0 0 1.4309" rgba="0.55 0.65 0.70 1"/>
    <geom name="wall_office_s3_east" type="box" pos="13.075 -9.05 1.7" size="0.075 1.95 1.7" rgba="0.80 0.78 0.72 1"/>

    <!-- south gallery's south wall (y -7.25 .. -7.1) with 1.0 m x 2.1 m doors to offices S2, S1 (two) -->
    <!-- and S3 -->
    <geom name="wall_gallery_south_seg1" type="box" pos="-8.45 -7.175 1.35" size="1.95 0.075 1.35" rgba="0.88 0.86 0.80 1"/>
    <geom name="door_lintel_office_s2" type="box" pos="-6 -7.175 2.4" size="0.5 0.075 0.3" rgba="0.78 0.74 0.66 1"/>
    <geom name="wall_gallery_south_seg2" type="box" pos="-3.5 -7.175 1.35" size="2 0.075 1.35" rgba="0.88 0.86 0.80 1"/>
    <geom name="door_lintel_office_s1_west" type="box" pos="-1 -7.175 2.4" size="0.5 0.075 0.3" rgba="0.78 0.74 0.66 1"/>
    <geom name="wall_gallery_south_seg3" type="box" pos="1 -7.175 1.35" size="1.5 0.075 1.35" rgba="0.88 0.86 0.80 1"/>
    <geom name="door_lintel_office_s1_east" type="box" pos="3 -7.175 2.4" size="0.5 0.075 0.3" rgba="0.78 0.74 0.66 1"/>
    <geom name="wall_gallery_south_seg4" type="box" pos="5.5 -7.175 1.35" size="2 0.075 1.35" rgba="0.88 0.86 0.80 1"/>
    <geom name="door_lintel_office_s3" type="box" pos="8 -7.175 2.4" size="0.5 0.075 0.3" rgba="0.78 0.74 0.66 1"/>
    <geom name="wall_gallery_south_seg5" type="box" pos="10.75 -7.175 1.35" size="2.25 0.075 1.35" rgba="0.88 0.86 0.80 1"/>
    <geom name="wall_office_s2_s1" type="box" pos="-3.075 -9.125 1.35" size="0.075 1.875 1.35" rgba="0.88 0.86 0.80 1"/>
    <geom name="wall_office_s1_s3" type="box" pos="5.075 -9.125 1.35" size="0.075 1.875 1.35" rgba="0.88 0.86 0.80 1"/>

    <!-- railings 0.1 m back from the void's edge: handrail at 1.0 m, mid rail, kick plate, posts about -->
    <!-- every 1.5 m -->
    <geom name="railing_south_handrail" type="box" pos="-1.014 -4.6 1.03" size="7.086 0.03 0.03" euler="0 0 0" rgba="0.35 0.35 0.38 1"/>
    <geom name="railing_south_midrail" type="box" pos="-1.014 -4.6 0.515" size="7.086 0.015 0.015" euler="0 0 0" rgba="0.35 0.35 0.38 1"/>
    <geom name="railing_south_kickplate" type="box" pos="-1.014 -4.6 0.05" size="7.086 0.01 0.05" euler="0 0 0" rgba="0.35 0.35 0.38 1"/>
    <geom name="railing_south_post_0" type="box" pos="-8.1 -4.6 0.5" size="0.025 0.025 0.5" euler="0 0 0" rgba="0.35 0.35 0.38 1"/>
    <geom name="railing_south_post_1" type="box" pos="-6.5253 -4.6 0.5" size="0.025 0.025 0.5" euler="0 0 0" rgba="0.35 0.35 0.38 1"/>
    <geom name="railing_south_post_2" type="box" pos="-4.9506 -4.6 0.5" size="0.025 0.025 0.5" euler="0 0 0" rgba="0.35 0.35 0.38 1"/>
    <geom name="railing_south_post_3" type="box" pos="-3.376 -4.6 0.5" size="0.025 0.025 0.5" euler="0 0 0" rgba="0.35 0.35 0.38 1"/>
    <geom name="railing_south_post_4" type="box" pos="-1.8013 -4.6 0.5" size="0.025 0.025 0.5" euler="0 0 0" rgba="0.35 0.35 0.38 1"/>
    <geom name="railing_south_post_5" type="box" pos="-0.2266 -4.6 0.5" size="0.025 0.025 0.5" euler="0 0 0" rgba="0.35 0.35 0.38 1"/>
    <geom name="railing_south_post_6" type="box" pos="1.3481 -4.6 0.5" size="0.025 0.025 0.5" euler="0 0 0" rgba="0.35 0.35 0.38 1"/>
    <geom name="railing_south_post_7" type="box" pos="2.9227 -4.6 0.5" size="0.025 0.025 0.5" euler="0 0 0" rgba="0.35 0.35 0.38 1"/>
    <geom name="railing_south_post_8" type="box" pos="4.4974 -4.6 0.5" size="0.025 0.025 0.5" euler="0 0 0" rgba="0.35 0.35 0.38 1"/>
    <geom name="railing_south_post_9" type="box" pos="6.0721 -4.6 0.5" size="0.025 0.025 0.5" euler="0 0 0" rgba="0.35 0.35 0.38 1"/>
    <geom name="railing_west_handrail" type="box" pos="-8.1 0 1.03" size="4.6 0.03 0.03" euler="0 0 1.5708" rgba="0.35 0.35 0.38 1"/>
    <geom name="railing_west_midrail" type="box" pos="-8.1 0 0.515" size="4.6 0.015 0.015" euler="0 0 1.5708" rgba="0.35 0.35 0.38 1"/>
    <geom name="railing_west_kickplate" type="box" pos="-8.1 0 0.05" size="4.6 0.01 0.05" euler="0 0 1.5708" rgba="0.35 0.35 0.38 1"/>
    <geom name="railing_west_post_1" type="box" pos="-8.1 -3.0667 0.5" size="0.025 0.025 0.5" euler="0 0 1.5708" rgba="0.35 0.35 0.38 1"/>
    <geom name="railing_west_post_2" type="box" pos="-8.1 -1.5333 0.5" size="0.025 0.025 0.5" euler="0 0 1.5708" rgba="0.35 0.35 0.38 1"/>
    <geom name="railing_west_post_3" type="box" pos="-8.1 0 0.5" size="0.025 0.025 0.5" euler="0 0 1.5708" rgba="0.35 0.35 0.38 1"/>
    <geom name="railing_west_post_4" type="box" pos="-8.1 1.5333 0.5" size="0.025 0.025 0.5" euler="0 0 1.5708" rgba="0.35 0.35 0.38 1"/>
    <geom name="railing_west_post_5" type="box" pos="-8.1 3.0667 0.5" size="0.025 0.025 0.5" euler="0 0 1.5708" rgba="0.35 0.35 0.38 1"/>
    <geom name="railing_west_post_6" type="box" pos="-8.1 4.6 0.5" size="0.025 0.025 0.5" euler="0 0 1.5708" rgba="0.35 0.35 0.38 1"/>
    <geom name="railing_north_handrail" type="box" pos="0.5194 4.6 1.03" size="8.6194 0.03 0.03" euler="0 0 0" rgba="0.35 0.35 0.38 1"/>
    <geom name="railing_north_midrail" type="box" pos="0.5194 4.6 0.515" size="8.6194 0.015 0.015" euler="0 0 0" rgba="0.35 0.35 0.38 1"/>
    <geom name="railing_north_kickplate" type="box" pos="0.5194 4.6 0.05" size="8.6194 0.01 0.05" euler="0 0 0" rgba="0.35 0.35 0.38 1"/>
    <geom name="railing_north_post_1" type="box" pos="-6.5328 4.6 0.5" size="0.025 0.025 0.5" euler="0 0 0" rgba="0.35 0.35 0.38 1"/>
    <geom name="railing_north_post_2" type="box" pos="-4.9657 4.6 0.5" size="0.025 0.025 0.5" euler="0 0 0" rgba="0.35 0.35 0.38 1"/>
    <geom name="railing_north_post_3" type="box" pos="-3.3985 4.6 0.5" size="0.025 0.025 0.5" euler="0 0 0" rgba="0.35 0.35 0.38 1"/>
    <geom name="railing_north_post_4" type="box" pos="-1.8314 4.6 0.5" size="0.025 0.025 0.5" euler="0 0 0" rgba="0.35 0.35 0.38 1"/>
    <geom name="railing_north_post_5" type="box" pos="-0.2642 4.6 0.5" size="0.025 0.025 0.5" euler="0 0 0" rgba="0.35 0.35 0.38 1"/>
    <geom name="railing_north_post_6" type="box" pos="1.303 4.6 0.5" size="0.025 0.025 0.5" euler="0 0 0" rgba="0.35 0.35 0.38 1"/>
    <geom name="railing_north_post_7" type="box" pos="2.8701 4.6 0.5" size="0.025 0.025 0.5" euler="0 0 0" rgba="0.35 0.35 0.38 1"/>
    <geom name="railing_north_post_8" type="box" pos="4.4373 4.6 0.5" size="0.025 0.025 0.5" euler="0 0 0" rgba="0.35 0.35 0.38 1"/>
    <geom name="railing_north_post_9" type="box" pos="6.0044 4.6 0.5" size="0.025 0.025 0.5" euler="0 0 0" rgba="0.35 0.35 0.38 1"/>
    <geom name="railing_north_post_10" type="box" pos="7.5716 4.6 0.5" size="0.025 0.025 0.5" euler="0 0 0" rgba="0.35 0.35 0.38 1"/>
    <geom name="railing_north_post_11" type="box" pos="9.1387 4.6 0.5" size="0.025 0.025 0.5" euler="0 0 0" rgba="0.35 0.35 0.38 1"/>
    <geom name="railing_east_handrail" type="box" pos="7.6054 0 1.03" size="4.8488 0.03 0.03" euler="0 0 1.249" rgba="0.35 0.35 0.38 1"/>
    <geom name="railing_east_midrail" type="box" pos="7.6054 0 0.515" size="4.8488 0.015 0.015" euler="0 0 1.249" rgba="0.35 0.35 0.38 1"/>
    <geom name="railing_east_kickplate" type="box" pos="7.6054 0 0.05" size="4.8488 0.01 0.05" euler="0 0 1.249" rgba="0.35 0.35 0.38 1"/>
    <geom name="railing_east_post_1" type="box" pos="6.5832 -3.0667 0.5" size="0.025 0.025 0.5" euler="0 0 1.249" rgba="0.35 0.35 0.38 1"/>
    <geom name="railing_east_post_2" type="box" pos="7.0943 -1.5333 0.5" size="0.025 0.025 0.5" euler="0 0 1.249" rgba="0.35 0.35 0.38 1"/>
    <geom name="railing_east_post_3" type="box" pos="7.6054 0 0.5" size="0.025 0.025 0.5" euler="0 0 1.249" rgba="0.35 0.35 0.38 1"/>
    <geom name="railing_east_post_4" type="box" pos="8.1165 1.5333 0.5" size="0.025 0.025 0.5" euler="0 0 1.249" rgba="0.35 0.35 0.38 1"/>
    <geom name="railing_east_post_5" type="box" pos="8.6276 3.0667 0.5" size="0.025 0.025 0.5" euler="0 0 1.249" rgba="0.35 0.35 0.38 1"/>
    <geom name="railing_east_post_6" type="box" pos="9.1387 4.6 0.5" size="0.025 0.025 0.5" euler="0 0 1.249" rgba="0.35 0.35 0.38 1"/>

    <!-- round columns (0.2 m) in the void beside its edges, lower floor to roof; one in the lobby (0.3 -->
    <!-- m) -->
    <geom name="column_void_1" type="cylinder" pos="-7.7 -4.2 -0.1" size="0.2 3.5" rgba="0.70 0.70 0.72 1"/>
    <geom name="column_void_2" type="cylinder" pos="-2.5 -4.2 -0.1" size="0.2 3.5" rgba="0.70 0.70 0.72 1"/>
    <geom name="column_void_3" type="cylinder" pos="3 -4.2 -0.1" size="0.2 3.5" rgba="0.70 0.70 0.72 1"/>
    <geom name="column_void_4" type="cylinder" pos="-7.7 4.2 -0.1" size="0.2 3.5" rgba="0.70 0.70 0.72 1"/>
    <geom name="column_void_5" type="cylinder" pos="-2.5 4.2 -0.1" size="0.2 3.5" rgba="0.70 0.70 0.72 1"/>
    <geom name="column_void_6" type="cylinder" pos="3 4.2 -0.1" size="0.2 3.5" rgba="0.70 0.70 0.72 1"/>
    <geom name="column_void_7" type="cylinder" pos="8.3 4.2 -0.1" size="0.2 3.5" rgba="0.70 0.70 0.72 1"/>
    <geom name="column_lobby" type="cylinder" pos="12.2 2.5 1.7" size="0.3 1.7" rgba="0.70 0.70 0.72 1"/>

    <!-- lobby (east of the void): reception desk and a sofa along the facade, a planter -->
    <geom name="reception_desk_lobby" type="box" pos="13.2 -2 0.55" size="1.5 0.4 0.55" euler="0 0 1.4309" rgba="0.55 0.38 0.22 1"/>
    <geom name="sofa_lobby" type="box" pos="13.9 4.2 0.4" size="0.9 0.4 0.4" euler="0 0 1.4309" rgba="0.30 0.35 0.50 1"/>
    <geom name="planter_lobby" type="cylinder" pos="12.3 -6.5 0.45" size="0.3 0.45" rgba="0.3 0.5 0.3 1"/>

    <!-- office S1 (x -3.0 .. 5.0, y -11.0 .. -7.25): pass-through office with two doors to the south -->
    <!-- gallery -->
    <geom name="desk_office_s1_1" type="box" pos="-1.7 -10.6 0.375" size="0.8 0.4 0.375" rgba="0.55 0.38 0.22 1"/>
    <geom name="desk_office_s1_2" type="box" pos="1.3 -10.6 0.375" size="0.8 0.4 0.375" rgba="0.55 0.38 0.22 1"/>
    <geom name="desk_office_s1_3" type="box" pos="3.8 -10.6 0.375" size="0.8 0.4 0.375" rgba="0.55 0.38 0.22 1"/>
    <geom name="cabinet_office_s1" type="box" pos="4.775 -9.05 0.95" size="0.225 0.75 0.95" rgba="0.45 0.48 0.52 1"/>
    <geom name="bookshelf_office_s1" type="box" pos="-2.825 -9 1" size="0.175 1 1" rgba="0.45 0.48 0.52 1"/>
    <!-- office S2 (x -10.4 .. -3.15) and office S3 (x 5.15 .. 13.0) -->
    <geom name="table_office_s2" type="box" pos="-6.5 -9.5 0.375" size="1.5 0.5 0.375" rgba="0.55 0.38 0.22 1"/>
    <geom name="cabinet_office_s2" type="box" pos="-10.175 -9.25 0.95" size="0.225 1.25 0.95" rgba="0.45 0.48 0.52 1"/>
    <geom name="desk_office_s3_1" type="box" pos="6.8 -10.6 0.375" size="0.8 0.4 0.375" rgba="0.55 0.38 0.22 1"/>
    <geom name="desk_office_s3_2" type="box" pos="10.3 -10.6 0.375" size="0.8 0.4 0.375" rgba="0.55 0.38 0.22 1"/>
    <geom name="cabinet_office_s3" type="box" pos="12.775 -9 0.95" size="0.225 1 0.95" rgba="0.45 0.48 0.52 1"/>

    <!-- lower floor: perimeter walls up to the slab, shop fronts under the south and north galleries, -->
    <!-- and a cafe -->
    <!-- under the void -->
    <geom name="wall_lower_south" type="box" pos="2.475 -11.075 -1.95" size="13.025 0.075 1.65" rgba="0.80 0.78 0.72 1"/>
    <geom name="wall_lower_north" type="box" pos="2.475 7.175 -1.95" size="13.025 0.075 1.65" rgba="0.80 0.78 0.72 1"/>
    <geom name="wall_lower_west" type="box" pos="-10.475 -1.95 -1.95" size="0.075 9.05 1.65" rgba="0.80 0.78 0.72 1"/>
    <geom name="wall_lower_east" type="box" pos="15.425 -1.95 -1.95" size="0.075 9.05 1.65" rgba="0.80 0.78 0.72 1"/>
    <geom name="shopfront_lower_south" type="box" pos="-2 -6.525 -1.95" size="7 0.075 1.65" rgba="0.88 0.86 0.80 1"/>
    <geom name="shopfront_lower_north" type="box" pos="-1 6.075 -1.95" size="8 0.075 1.65" rgba="0.88 0.86 0.80 1"/>
    <geom name="cafe_counter_lower" type="box" pos="-4.5 1.85 -3.05" size="1.5 0.35 0.55" rgba="0.55 0.38 0.22 1"/>
    <geom name="cafe_table_lower_1" type="cylinder" pos="-1 -1.5 -3.225" size="0.4 0.375" rgba="0.55 0.38 0.22 1"/>
    <geom name="cafe_table_lower_2" type="cylinder" pos="1.5 -1 -3.225" size="0.4 0.375" rgba="0.55 0.38 0.22 1"/>
    <geom name="cafe_table_lower_3" type="cylinder" pos="1 1.8 -3.225" size="0.4 0.375" rgba="0.55 0.38 0.22 1"/>
    <geom name="cafe_table_lower_4" type="cylinder" pos="4 0.5 -3.225" size="0.4 0.375" rgba="0.55 0.38 0.22 1"/>
    <geom name="bench_lower" type="box" pos="-5.5 -2.75 -3.375" size="1 0.25 0.225" rgba="0.55 0.38 0.22 1"/>
    <geom name="sculpture_lower" type="cylinder" pos="5.5 -2.5 -2.35" size="0.5 1.25" rgba="0.60 0.30 0.20 1"/>
  </worldbody>
</mujoco>
