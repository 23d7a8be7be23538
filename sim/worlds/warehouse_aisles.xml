<mujoco model="warehouse_aisles">
  <!-- nodlab static world (held-out validation): a warehouse hall, 36 m x 24 m clear, roof deck at z = 7.0 -->
  <!-- under five girders, floor z = 0. Five rows of pallet racking (west and east blocks, a 3 m cross -->
  <!-- aisle) form 2.8 m aisles; seven round columns; a loading area with three dock doors, staged pallets, -->
  <!-- a forklift and a site office along the east side. Walls 0.2 m thick. -->
  <!-- Static geometry only; the vehicle is added by the simulator. -->
  <compiler angle="radian"/>

  <worldbody>
    <light name="light_warehouse_aisles_key" directional="true" castshadow="false" pos="0 0 30" dir="0.3 0.2 -1" diffuse="0.7 0.7 0.7" specular="0.1 0.1 0.1"/>
    <light name="light_warehouse_aisles_fill" directional="true" castshadow="false" pos="0 0 30" dir="-0.4 -0.3 -1" diffuse="0.3 0.3 0.3" specular="0.1 0.1 0.1"/>

    <!-- floor (top face z = 0) and the roof deck (lower face z = 7.0) over the hall (clear x -18 .. 18, -->
    <!-- y -12 .. 12) -->
    <geom name="floor" type="plane" pos="0 0 0" size="19 13 0.1" rgba="0.32 0.30 0.28 1"/>
    <geom name="roof" type="box" pos="0 0 7.1" size="18.2 12.2 0.1" rgba="0.93 0.93 0.92 1"/>
    <!-- roof girders across the hall, 0.3 m wide, 0.7 m deep -->
    <geom name="roof_girder_1" type="box" pos="-12 0 6.65" size="0.15 12 0.35" rgba="0.25 0.35 0.60 1"/>
    <geom name="roof_girder_2" type="box" pos="-6 0 6.65" size="0.15 12 0.35" rgba="0.25 0.35 0.60 1"/>
    <geom name="roof_girder_3" type="box" pos="0 0 6.65" size="0.15 12 0.35" rgba="0.25 0.35 0.60 1"/>
    <geom name="roof_girder_4" type="box" pos="6 0 6.65" size="0.15 12 0.35" rgba="0.25 0.35 0.60 1"/>
    <geom name="roof_girder_5" type="box" pos="12 0 6.65" size="0.15 12 0.35" rgba="0.25 0.35 0.60 1"/>

    <!-- outer walls 0.2 m thick: interior faces at x = -18, 18 and y = -12, 12 -->
    <geom name="wall_outer_south" type="box" pos="0 -12.1 3.5" size="18.2 0.1 3.5" rgba="0.80 0.78 0.72 1"/>
    <geom name="wall_outer_north" type="box" pos="0 12.1 3.5" size="18.2 0.1 3.5" rgba="0.80 0.78 0.72 1"/>
    <geom name="wall_outer_west" type="box" pos="-18.1 0 3.5" size="0.1 12 3.5" rgba="0.80 0.78 0.72 1"/>
    <!-- east wall with three dock doors (3.0 m x 4.0 m), roller shutters closed 0.15 m back in the -->
    <!-- openings -->
    <geom name="wall_outer_east_seg1" type="box" pos="18.1 -10.75 3.5" size="0.1 1.25 3.5" rgba="0.80 0.78 0.72 1"/>
    <geom name="lintel_dock_1" type="box" pos="18.1 -8 5.5" size="0.1 1.5 1.5" rgba="0.78 0.74 0.66 1"/>
    <geom name="wall_outer_east_seg2" type="box" pos="18.1 -5.5 3.5" size="0.1 1 3.5" rgba="0.80 0.78 0.72 1"/>
    <geom name="lintel_dock_2" type="box" pos="18.1 -3 5.5" size="0.1 1.5 1.5" rgba="0.78 0.74 0.66 1"/>
    <geom name="wall_outer_east_seg3" type="box" pos="18.1 -0.5 3.5" size="0.1 1 3.5" rgba="0.80 0.78 0.72 1"/>
    <geom name="lintel_dock_3" type="box" pos="18.1 2 5.5" size="0.1 1.5 1.5" rgba="0.78 0.74 0.66 1"/>
    <geom name="wall_outer_east_seg4" type="box" pos="18.1 7.75 3.5" size="0.1 4.25 3.5" rgba="0.80 0.78 0.72 1"/>
    <geom name="shutter_dock_1" type="box" pos="18.175 -8 2" size="0.025 1.5 2" rgba="0.55 0.57 0.60 1"/>
    <geom name="bumper_dock_1_s" type="box" pos="17.925 -9.725 1.05" size="0.075 0.125 0.15" rgba="0.1 0.1 0.1 1"/>
    <geom name="bumper_dock_1_n" type="box" pos="17.925 -6.275 1.05" size="0.075 0.125 0.15" rgba="0.1 0.1 0.1 1"/>
    <geom name="shutter_dock_2" type="box" pos="18.175 -3 2" size="0.025 1.5 2" rgba="0.55 0.57 0.60 1"/>
    <geom name="bumper_dock_2_s" type="box" pos="17.925 -4.725 1.05" size="0.075 0.125 0.15" rgba="0.1 0.1 0.1 1"/>
    <geom name="bumper_dock_2_n" type="box" pos="17.925 -1.275 1.05" size="0.075 0.125 0.15" rgba="0.1 0.1 0.1 1"/>
    <geom name="shutter_dock_3" type="box" pos="18.175 2 2" size="0.025 1.5 2" rgba="0.55 0.57 0.60 1"/>
    <geom name="bumper_dock_3_s" type="box" pos="17.925 0.275 1.05" size="0.075 0.125 0.15" rgba="0.1 0.1 0.1 1"/>
    <geom name="bumper_dock_3_n" type="box" pos="17.925 3.725 1.05" size="0.075 0.125 0.15" rgba="0.1 0.1 0.1 1"/>

    <!-- pallet racking: five rows 1.1 m deep along x (centres y = -9.5, -5.6, -1.7, 2.2, 6.1), 2.8 m -->
    <!-- aisles between -->
    <!-- them, each row in a west block (x -15.0 .. -6.5) and an east block (x -3.5 .. 4.5) with a 3 m -->
    <!-- cross aisle; -->
    <!-- three bays per block, 0.1 m posts at front and back, beam pairs every 1.5 m, 3.2 / 4.7 / 6.2 m -->
    <!-- tall; -->
    <!-- two pallet slots per bay and level, some empty -->
    <!-- rack_1w: y -10.05 .. -8.95, x -15.0 .. -6.5, 6.2 m tall -->
    <geom name="rack_1w_post_1_front" type="box" pos="-14.95 -10 3.1" size="0.05 0.05 3.1" rgba="0.25 0.35 0.60 1"/>
    <geom name="rack_1w_post_1_back" type="box" pos="-14.95 -9 3.1" size="0.05 0.05 3.1" rgba="0.25 0.35 0.60 1"/>
    <geom name="rack_1w_post_2_front" type="box" pos="-12.1667 -10 3.1" size="0.05 0.05 3.1" rgba="0.25 0.35 0.60 1"/>
    <geom name="rack_1w_post_2_back" type="box" pos="-12.1667 -9 3.1" size="0.05 0.05 3.1" rgba="0.25 0.35 0.60 1"/>
    <geom name="rack_1w_post_3_front" type="box" pos="-9.3333 -10 3.1" size="0.05 0.05 3.1" rgba="0.25 0.35 0.60 1"/>
    <geom name="rack_1w_post_3_back" type="box" pos="-9.3333 -9 3.1" size="0.05 0.05 3.1" rgba="0.25 0.35 0.60 1"/>
    <geom name="rack_1w_post_4_front" type="box" pos="-6.55 -10 3.1" size="0.05 0.05 3.1" rgba="0.25 0.35 0.60 1"/>
    <geom name="rack_1w_post_4_back" type="box" pos="-6.55 -9 3.1" size="0.05 0.05 3.1" rgba="0.25 0.35 0.60 1"/>
    <geom name="rack_1w_beam_1p5_front" type="box" pos="-10.75 -10.025 1.44" size="4.25 0.025 0.06" rgba="0.90 0.45 0.10 1"/>
    <geom name="rack_1w_beam_1p5_back" type="box" pos="-10.75 -8.975 1.44" size="4.25 0.025 0.06" rgba="0.90 0.45 0.10 1"/>
    <geom name="rack_1w_beam_3_front" type="box" pos="-10.75 -10.025 2.94" size="4.25 0.025 0.06" rgba="0.90 0.45 0.10 1"/>
    <geom name="rack_1w_beam_3_back" type="box" pos="-10.75 -8.975 2.94" size="4.25 0.025 0.06" rgba="0.90 0.45 0.10 1"/>
    <geom name="rack_1w_beam_4p5_front" type="box" pos="-10.75 -10.025 4.44" size="4.25 0.025 0.06" rgba="0.90 0.45 0.10 1"/>
    <geom name="rack_1w_beam_4p5_back" type="box" pos="-10.75 -8.975 4.44" size="4.25 0.025 0.06" rgba="0.90 0.45 0.10 1"/>
    <geom name="rack_1w_beam_6p2_front" type="box" pos="-10.75 -10.025 6.14" size="4.25 0.025 0.06" rgba="0.90 0.45 0.10 1"/>
    <geom name="rack_1w_beam_6p2_back" type="box" pos="-10.75 -8.975 6.14" size="4.25 0.025 0.06" rgba="0.90 0.45 0.10 1"/>
    <geom name="rack_1w_load_b1_l0_s1" type="box" pos="-14.2201 -9.4933 0.4188" size="0.5887 0.4072 0.4188" rgba="0.72 0.58 0.40 1"/>
    <geom name="rack_1w_load_b1_l0_s2" type="box" pos="-12.9123 -9.5302 0.4791" size="0.5839 0.4418 0.4791" rgba="0.72 0.58 0.40 1"/>
    <geom name="rack_1w_load_b1_l1_s1" type="box" pos="-14.2458 -9.4666 1.9876" size="0.5907 0.4627 0.4876" rgba="0.72 0.58 0.40 1"/>
    <geom name="rack_1w_load_b1_l2_s2" type="box" pos="-12.8924 -9.4935 3.4821" size="0.59 0.4541 0.4821" rgba="0.80 0.82 0.85 1"/>
    <geom name="rack_1w_load_b1_l3_s2" type="box" pos="-12.8952 -9.5395 4.8194" size="0.5521 0.4548 0.3194" rgba="0.72 0.58 0.40 1"/>
    <geom name="rack_1w_load_b2_l0_s1" type="box" pos="-11.4167 -9.4547 0.4175" size="0.5601 0.4466 0.4175" rgba="0.72 0.58 0.40 1"/>
    <geom name="rack_1w_load_b2_l0_s2" type="box" pos="-10.082 -9.4979 0.5844" size="0.5476 0.4574 0.5844" rgba="0.80 0.82 0.85 1"/>
    <geom name="rack_1w_load_b2_l1_s1" type="box" pos="-11.4589 -9.5327 1.9112" size="0.5543 0.4512 0.4112" rgba="0.72 0.58 0.40 1"/>
    <geom name="rack_1w_load_b2_l1_s2" type="box" pos="-10.092 -9.4744 2.066" size="0.5278 0.4558 0.566" rgba="0.72 0.58 0.40 1"/>
    <geom name="rack_1w_load_b2_l2_s1" type="box" pos="-11.4285 -9.463 3.607" size="0.5554 0.4456 0.607" rgba="0.72 0.58 0.40 1"/>
    <geom name="rack_1w_load_b2_l2_s2" type="box" pos="-10.0528 -9.4892 3.5214" size="0.5951 0.431 0.5214" rgba="0.72 0.58 0.40 1"/>
    <geom name="rack_1w_load_b2_l3_s1" type="box" pos="-11.4232 -9.5075 4.8546" size="0.5711 0.4023 0.3546" rgba="0.72 0.58 0.40 1"/>
    <geom name="rack_1w_load_b2_l3_s2" type="box" pos="-10.0794 -9.5053 5.098" size="0.5836 0.4738 0.598" rgba="0.72 0.58 0.40 1"/>
    <geom name="rack_1w_load_b3_l0_s2" type="box" pos="-7.2478 -9.4868 0.3905" size="0.5588 0.4819 0.3905" rgba="0.72 0.58 0.40 1"/>
    <geom name="rack_1w_load_b3_l1_s1" type="box" pos="-8.6197 -9.5642 1.8492" size="0.5488 0.4231 0.3492" rgba="0.80 0.82 0.85 1"/>
    <geom name="rack_1w_load_b3_l2_s1" type="box" pos="-8.6267 -9.5161 3.42" size="0.5558 0.4004 0.42" rgba="0.80 0.82 0.85 1"/>
    <geom name="rack_1w_load_b3_l2_s2" type="box" pos="-7.2493 -9.4985 3.5404" size="0.5906 0.495 0.5404" rgba="0.72 0.58 0.40 1"/>
    <geom name="rack_1w_load_b3_l3_s1" type="box" pos="-8.59 -9.5044 4.9297" size="0.5415 0.4798 0.4297" rgba="0.72 0.58 0.40 1"/>
    <geom name="rack_1w_load_b3_l3_s2" type="box" pos="-7.2894 -9.5002 4.8357" size="0.57 0.4985 0.3357" rgba="0.80 0.82 0.85 1"/>
    <!-- rack_1e: y -10.05 .. -8.95, x -3.5 .. 4.5, 4.7 m tall -->
    <geom name="rack_1e_post_1_front" type="box" pos="-3.45 -10 2.35" size="0.05 0.05 2.35" rgba="0.25 0.35 0.60 1"/>
    <geom name="rack_1e_post_1_back" type="box" pos="-3.45 -9 2.35" size="0.05 0.05 2.35" rgba="0.25 0.35 0.60 1"/>
    <geom name="rack_1e_post_2_front" type="box" pos="-0.8333 -10 2.35" size="0.05 0.05 2.35" rgba="0.25 0.35 0.60 1"/>
    <geom name="rack_1e_post_2_back" type="box" pos="-0.8333 -9 2.35" size="0.05 0.05 2.35" rgba="0.25 0.35 0.60 1"/>
    <geom name="rack_1e_post_3_front" type="box" pos="1.8333 -10 2.35" size="0.05 0.05 2.35" rgba="0.25 0.35 0.60 1"/>
    <geom name="rack_1e_post_3_back" type="box" pos="1.8333 -9 2.35" size="0.05 0.05 2.35" rgba="0.25 0.35 0.60 1"/>
    <geom name="rack_1e_post_4_front" type="box" pos="4.45 -10 2.35" size="0.05 0.05 2.35" rgba="0.25 0.35 0.60 1"/>
    <geom name="rack_1e_post_4_back" type="box" pos="4.45 -9 2.35" size="0.05 0.05 2.35" rgba="0.25 0.35 0.60 1"/>
    <geom name="rack_1e_beam_1p5_front" type="box" pos="0.5 -10.025 1.44" size="4 0.025 0.06" rgba="0.90 0.45 0.10 1"/>
    <geom name="rack_1e_beam_1p5_back" type="box" pos="0.5 -8.975 1.44" size="4 0.025 0.06" rgba="0.90 0.45 0.10 1"/>
    <geom name="rack_1e_beam_3_front" type="box" pos="0.5 -10.025 2.94" size="4 0.025 0.06" rgba="0.90 0.45 0.10 1"/>
    <geom name="rack_1e_beam_3_back" type="box" pos="0.5 -8.975 2.94" size="4 0.025 0.06" rgba="0.90 0.45 0.10 1"/>
    <geom name="rack_1e_beam_4p7_front" type="box" pos="0.5 -10.025 4.64" size="4 0.025 0.06" rgba="0.90 0.45 0.10 1"/>
    <geom name="rack_1e_beam_4p7_back" type="box" pos="0.5 -8.975 4.64" size="4 0.025 0.06" rgba="0.90 0.45 0.10 1"/>
    <geom name="rack_1e_load_b1_l2_s1" type="box" pos="-2.7484 -9.5271 3.382" size="0.5873 0.4614 0.382" rgba="0.72 0.58 0.40 1"/>
    <geom name="rack_1e_load_b1_l2_s2" type="box" pos="-1.5356 -9.4511 3.4561" size="0.5536 0.4488 0.4561" rgba="0.72 0.58 0.40 1"/>
    <geom name="rack_1e_load_b2_l1_s1" type="box" pos="-0.1219 -9.58 2.1091" size="0.5801 0.4161 0.6091" rgba="0.80 0.82 0.85 1"/>
    <geom name="rack_1e_load_b2_l1_s2" type="box" pos="1.1665 -9.5098 2.0089" size="0.5482 0.4758 0.5089" rgba="0.72 0.58 0.40 1"/>
    <geom name="rack_1e_load_b2_l2_s1" type="box" pos="-0.1497 -9.4547 3.4731" size="0.5804 0.4167 0.4731" rgba="0.80 0.82 0.85 1"/>
    <geom name="rack_1e_load_b2_l2_s2" type="box" pos="1.1604 -9.4989 3.562" size="0.5833 0.4985 0.562" rgba="0.72 0.58 0.40 1"/>
    <geom name="rack_1e_load_b3_l0_s1" type="box" pos="2.5136 -9.5607 0.3091" size="0.5722 0.4356 0.3091" rgba="0.72 0.58 0.40 1"/>
    <geom name="rack_1e_load_b3_l0_s2" type="box" pos="3.7771 -9.4595 0.535" size="0.5746 0.4344 0.535" rgba="0.72 0.58 0.40 1"/>
    <geom name="rack_1e_load_b3_l1_s1" type="box" pos="2.4957 -9.5469 1.8664" size="0.5618 0.4227 0.3664" rgba="0.80 0.82 0.85 1"/>
    <geom name="rack_1e_load_b3_l1_s2" type="box" pos="3.7409 -9.5028 2.009" size="0.5434 0.4909 0.509" rgba="0.80 0.82 0.85 1"/>
    <geom name="rack_1e_load_b3_l2_s2" type="box" pos="3.7528 -9.5015 3.5066" size="0.5358 0.4889 0.5066" rgba="0.72 0.58 0.40 1"/>
    <!-- rack_2w: y -6.15 .. -5.05, x -15.0 .. -6.5, 4.7 m tall -->
    <geom name="rack_2w_post_1_front" type="box" pos="-14.95 -6.1 2.35" size="0.05 0.05 2.35" rgba="0.25 0.35 0.60 1"/>
    <geom name="rack_2w_post_1_back" type="box" pos="-14.95 -5.1 2.35" size="0.05 0.05 2.35" rgba="0.25 0.35 0.60 1"/>
    <geom name="rack_2w_post_2_front" type="box" pos="-12.1667 -6.1 2.35" size="0.05 0.05 2.35" rgba="0.25 0.35 0.60 1"/>
    <geom name="rack_2w_post_2_back" type="box" pos="-12.1667 -5.1 2.35" size="0.05 0.05 2.35" rgba="0.25 0.35 0.60 1"/>
    <geom name="rack_2w_post_3_front" type="box" pos="-9.3333 -6.1 2.35" size="0.05 0.05 2.35" rgba="0.25 0.35 0.60 1"/>
    <geom name="rack_2w_post_3_back" type="box" pos="-9.3333 -5.1 2.35" size="0.05 0.05 2.35" rgba="0.25 0.35 0.60 1"/>
    <geom name="rack_2w_post_4_front" type="box" pos="-6.55 -6.1 2.35" size="0.05 0.05 2.35" rgba="0.25 0.35 0.60 1"/>
    <geom name="rack_2w_post_4_back" type="box" pos="-6.55 -5.1 2.35" size="0.05 0.05 2.35" rgba="0.25 0.35 0.60 1"/>
    <geom name="rack_2w_beam_1p5_front" type="box" pos="-10.75 -6.125 1.44" size="4.25 0.025 0.06" rgba="0.90 0.45 0.10 1"/>
    <geom name="rack_2w_beam_1p5_back" type="box" pos="-10.75 -5.075 1.44" size="4.25 0.025 0.06" rgba="0.90 0.45 0.10 1"/>
    <geom name="rack_2w_beam_3_front" type="box" pos="-10.75 -6.125 2.94" size="4.25 0.025 0.06" rgba="0.90 0.45 0.10 1"/>
    <geom name="rack_2w_beam_3_back" type="box" pos="-10.75 -5.075 2.94" size="4.25 0.025 0.06" rgba="0.90 0.45 0.10 1"/>
    <geom name="rack_2w_beam_4p7_front" type="box" pos="-10.75 -6.125 4.64" size="4.25 0.025 0.06" rgba="0.90 0.45 0.10 1"/>
    <geom name="rack_2w_beam_4p7_back" type="box" pos="-10.75 -5.075 4.64" size="4.25 0.025 0.06" rgba="0.90 0.45 0.10 1"/>
    <geom name="rack_2w_load_b1_l0_s1" type="box" pos="-14.2354 -5.5465 0.5356" size="0.5271 0.4401 0.5356" rgba="0.72 0.58 0.40 1"/>
    <geom name="rack_2w_load_b1_l0_s2" type="box" pos="-12.8821 -5.5833 0.4988" size="0.5979 0.4465 0.4988" rgba="0.80 0.82 0.85 1"/>
    <geom name="rack_2w_load_b1_l1_s1" type="box" pos="-14.2381 -5.6333 1.8046" size="0.5507 0.4549 0.3046" rgba="0.80 0.82 0.85 1"/>
    <geom name="rack_2w_load_b1_l1_s2" type="box" pos="-12.8615 -5.5579 2.0685" size="0.5605 0.4434 0.5685" rgba="0.72 0.58 0.40 1"/>
    <geom name="rack_2w_load_b2_l0_s1" type="box" pos="-11.4438 -5.5695 0.3198" size="0.5427 0.4544 0.3198" rgba="0.80 0.82 0.85 1"/>
    <geom name="rack_2w_load_b2_l0_s2" type="box" pos="-10.0617 -5.6015 0.5983" size="0.5656 0.4904 0.5983" rgba="0.80 0.82 0.85 1"/>
    <geom name="rack_2w_load_b2_l2_s1" type="box" pos="-11.4167 -5.5784 3.3487" size="0.5345 0.4609 0.3487" rgba="0.72 0.58 0.40 1"/>
    <geom name="rack_2w_load_b2_l2_s2" type="box" pos="-10.0633 -5.5975 3.4805" size="0.5456 0.4326 0.4805" rgba="0.72 0.58 0.40 1"/>
    <geom name="rack_2w_load_b3_l0_s1" type="box" pos="-8.631 -5.6771 0.447" size="0.5957 0.4042 0.447" rgba="0.72 0.58 0.40 1"/>
    <geom name="rack_2w_load_b3_l0_s2" type="box" pos="-7.2742 -5.5996 0.4665" size="0.5316 0.4613 0.4665" rgba="0.80 0.82 0.85 1"/>
    <geom name="rack_2w_load_b3_l1_s1" type="box" pos="-8.5941 -5.6248 1.97" size="0.5619 0.4508 0.47" rgba="0.72 0.58 0.40 1"/>
    <geom name="rack_2w_load_b3_l1_s2" type="box" pos="-7.2887 -5.6092 1.9275" size="0.533 0.4448 0.4275" rgba="0.72 0.58 0.40 1"/>
    <!-- rack_2e: y -6.15 .. -5.05, x -3.5 .. 4.5, 6.2 m tall -->
    <geom name="rack_2e_post_1_front" type="box" pos="-3.45 -6.1 3.1" size="0.05 0.05 3.1" rgba="0.25 0.35 0.60 1"/>
    <geom name="rack_2e_post_1_back" type="box" pos="-3.45 -5.1 3.1" size="0.05 0.05 3.1" rgba="0.25 0.35 0.60 1"/>
    <geom name="rack_2e_post_2_front" type="box" pos="-0.8333 -6.1 3.1" size="0.05 0.05 3.1" rgba="0.25 0.35 0.60 1"/>
    <geom name="rack_2e_post_2_back" type="box" pos="-0.8333 -5.1 3.1" size="0.05 0.05 3.1" rgba="0.25 0.35 0.60 1"/>
    <geom name="rack_2e_post_3_front" type="box" pos="1.8333 -6.1 3.1" size="0.05 0.05 3.1" rgba="0.25 0.35 0.60 1"/>
    <geom name="rack_2e_post_3_back" type="box" pos="1.8333 -5.1 3.1" size="0.05 0.05 3.1" rgba="0.25 0.35 0.60 1"/>
    <geom name="rack_2e_post_4_front" type="box" pos="4.45 -6.1 3.1" size="0.05 0.05 3.1" rgba="0.25 0.35 0.60 1"/>
    <geom name="rack_2e_post_4_back" type="box" pos="4.45 -5.1 3.1" size="0.05 0.05 3.1" rgba="0.25 0.35 0.60 1"/>
    <geom name="rack_2e_beam_1p5_front" type="box" pos="0.5 -6.125 1.44" size="4 0.025 0.06" rgba="0.90 0.45 0.10 1"/>
    <geom name="rack_2e_beam_1p5_back" type="box" pos="0.5 -5.075 1.44" size="4 0.025 0.06" rgba="0.90 0.45 0.10 1"/>
    <geom name="rack_2e_beam_3_front" type="box" pos="0.5 -6.125 2.94" size="4 0.025 0.06" rgba="0.90 0.45 0.10 1"/>
    <geom name="rack_2e_beam_3_back" type="box" pos="0.5 -5.075 2.94" size="4 0.025 0.06" rgba="0.90 0.45 0.10 1"/>
    <geom name="rack_2e_beam_4p5_front" type="box" pos="0.5 -6.125 4.44" size="4 0.025 0.06" rgba="0.90 0.45 0.10 1"/>
    <geom name="rack_2e_beam_4p5_back" type="box" pos="0.5 -5.075 4.44" size="4 0.025 0.06" rgba="0.90 0.45 0.10 1"/>
    <geom name="rack_2e_beam_6p2_front" type="box" pos="0.5 -6.125 6.14" size="4 0.025 0.06" rgba="0.90 0.45 0.10 1"/>
    <geom name="rack_2e_beam_6p2_back" type="box" pos="0.5 -5.075 6.14" size="4 0.025 0.06" rgba="0.90 0.45 0.10 1"/>
    <geom name="rack_2e_load_b1_l0_s2" type="box" pos="-1.4887 -5.5635 0.5146" size="0.5304 0.4154 0.5146" rgba="0.72 0.58 0.40 1"/>
    <geom name="rack_2e_load_b1_l1_s1" type="box" pos="-2.7728 -5.6206 2.0876" size="0.5789 0.4747 0.5876" rgba="0.72 0.58 0.40 1"/>
    <geom name="rack_2e_load_b1_l1_s2" type="box" pos="-1.5328 -5.5982 1.9102" size="0.5267 0.4432 0.4102" rgba="0.72 0.58 0.40 1"/>
    <geom name="rack_2e_load_b1_l2_s1" type="box" pos="-2.7789 -5.6055 3.5285" size="0.5823 0.4338 0.5285" rgba="0.72 0.58 0.40 1"/>
    <geom name="rack_2e_load_b1_l2_s2" type="box" pos="-1.5118 -5.5092 3.5562" size="0.5424 0.4064 0.5562" rgba="0.72 0.58 0.40 1"/>
    <geom name="rack_2e_load_b1_l3_s2" type="box" pos="-1.5316 -5.5844 5.0761" size="0.5212 0.4756 0.5761" rgba="0.80 0.82 0.85 1"/>
    <geom name="rack_2e_load_b2_l0_s1" type="box" pos="-0.1627 -5.5989 0.5276" size="0.5806 0.4919 0.5276" rgba="0.72 0.58 0.40 1"/>
    <geom name="rack_2e_load_b2_l0_s2" type="box" pos="1.1227 -5.6048 0.3055" size="0.54 0.4895 0.3055" rgba="0.72 0.58 0.40 1"/>
    <geom name="rack_2e_load_b2_l1_s1" type="box" pos="-0.1203 -5.5323 1.9475" size="0.5937 0.4067 0.4475" rgba="0.72 0.58 0.40 1"/>
    <geom name="rack_2e_load_b2_l1_s2" type="box" pos="1.1666 -5.6346 2.0306" size="0.5687 0.4622 0.5306" rgba="0.72 0.58 0.40 1"/>
    <geom name="rack_2e_load_b2_l2_s1" type="box" pos="-0.1608 -5.5983 3.4726" size="0.5804 0.4932 0.4726" rgba="0.72 0.58 0.40 1"/>
    <geom name="rack_2e_load_b2_l2_s2" type="box" pos="1.1223 -5.6629 3.3814" size="0.5625 0.4347 0.3814" rgba="0.72 0.58 0.40 1"/>
    <geom name="rack_2e_load_b2_l3_s2" type="box" pos="1.1425 -5.608 5.014" size="0.5266 0.4246 0.514" rgba="0.80 0.82 0.85 1"/>
    <geom name="rack_2e_load_b3_l0_s1" type="box" pos="2.5326 -5.5992 0.5235" size="0.552 0.4393 0.5235" rgba="0.72 0.58 0.40 1"/>
    <geom name="rack_2e_load_b3_l0_s2" type="box" pos="3.7832 -5.6069 0.413" size="0.5267 0.4636 0.413" rgba="0.72 0.58 0.40 1"/>
    <geom name="rack_2e_load_b3_l1_s1" type="box" pos="2.52 -5.6017 1.818" size="0.5881 0.488 0.318" rgba="0.80 0.82 0.85 1"/>
    <geom name="rack_2e_load_b3_l1_s2" type="box" pos="3.7811 -5.637 1.8952" size="0.5239 0.4282 0.3952" rgba="0.72 0.58 0.40 1"/>
    <geom name="rack_2e_load_b3_l2_s2" type="box" pos="3.7627 -5.5349 3.4051" size="0.5889 0.4329 0.4051" rgba="0.72 0.58 0.40 1"/>
    <geom name="rack_2e_load_b3_l3_s1" type="box" pos="2.5039 -5.6236 4.9543" size="0.566 0.4001 0.4543" rgba="0.80 0.82 0.85 1"/>
    <geom name="rack_2e_load_b3_l3_s2" type="box" pos="3.7874 -5.5424 4.8468" size="0.5706 0.4091 0.3468" rgba="0.80 0.82 0.85 1"/>
    <!-- rack_3w: y -2.25 .. -1.15, x -15.0 .. -6.5, 3.2 m tall -->
    <geom name="rack_3w_post_1_front" type="box" pos="-14.95 -2.2 1.6" size="0.05 0.05 1.6" rgba="0.25 0.35 0.60 1"/>
    <geom name="rack_3w_post_1_back" type="box" pos="-14.95 -1.2 1.6" size="0.05 0.05 1.6" rgba="0.25 0.35 0.60 1"/>
    <geom name="rack_3w_post_2_front" type="box" pos="-12.1667 -2.2 1.6" size="0.05 0.05 1.6" rgba="0.25 0.35 0.60 1"/>
    <geom name="rack_3w_post_2_back" type="box" pos="-12.1667 -1.2 1.6" size="0.05 0.05 1.6" rgba="0.25 0.35 0.60 1"/>
    <geom name="rack_3w_post_3_front" type="box" pos="-9.3333 -2.2 1.6" size="0.05 0.05 1.6" rgba="0.25 0.35 0.60 1"/>
    <geom name="rack_3w_post_3_back" type="box" pos="-9.3333 -1.2 1.6" size="0.05 0.05 1.6" rgba="0.25 0.35 0.60 1"/>
    <geom name="rack_3w_post_4_front" type="box" pos="-6.55 -2.2 1.6" size="0.05 0.05 1.6" rgba="0.25 0.35 0.60 1"/>
    <geom name="rack_3w_post_4_back" type="box" pos="-6.55 -1.2 1.6" size="0.05 0.05 1.6" rgba="0.25 0.35 0.60 1"/>
    <geom name="rack_3w_beam_1p5_front" type="box" pos="-10.75 -2.225 1.44" size="4.25 0.025 0.06" rgba="0.90 0.45 0.10 1"/>
    <geom name="rack_3w_beam_1p5_back" type="box" pos="-10.75 -1.175 1.44" size="4.25 0.025 0.06" rgba="0.90 0.45 0.10 1"/>
    <geom name="rack_3w_beam_3p2_front" type="box" pos="-10.75 -2.225 3.14" size="4.25 0.025 0.06" rgba="0.90 0.45 0.10 1"/>
    <geom name="rack_3w_beam_3p2_back" type="box" pos="-10.75 -1.175 3.14" size="4.25 0.025 0.06" rgba="0.90 0.45 0.10 1"/>
    <geom name="rack_3w_load_b1_l1_s1" type="box" pos="-14.224 -1.6764 2.0137" size="0.5825 0.4529 0.5137" rgba="0.80 0.82 0.85 1"/>
    <geom name="rack_3w_load_b1_l1_s2" type="box" pos="-12.8716 -1.7003 1.8924" size="0.5553 0.4721 0.3924" rgba="0.80 0.82 0.85 1"/>
    <geom name="rack_3w_load_b2_l0_s1" type="box" pos="-11.4132 -1.6972 0.5385" size="0.5967 0.4892 0.5385" rgba="0.80 0.82 0.85 1"/>
    <geom name="rack_3w_load_b2_l1_s1" type="box" pos="-11.4132 -1.6872 1.9898" size="0.5622 0.4805 0.4898" rgba="0.80 0.82 0.85 1"/>
    <geom name="rack_3w_load_b2_l1_s2" type="box" pos="-10.0829 -1.7711 1.9172" size="0.548 0.4031 0.4172" rgba="0.72 0.58 0.40 1"/>
    <geom name="rack_3w_load_b3_l0_s1" type="box" pos="-8.6395 -1.6938 0.3795" size="0.5661 0.4019 0.3795" rgba="0.72 0.58 0.40 1"/>
    <geom name="rack_3w_load_b3_l1_s1" type="box" pos="-8.6123 -1.6852 1.8215" size="0.5439 0.4535 0.3215" rgba="0.80 0.82 0.85 1"/>
    <geom name="rack_3w_load_b3_l1_s2" type="box" pos="-7.2501 -1.6608 1.875" size="0.5393 0.4235 0.375" rgba="0.80 0.82 0.85 1"/>
    <!-- rack_3e: y -2.25 .. -1.15, x -3.5 .. 4.5, 4.7 m tall -->
    <geom name="rack_3e_post_1_front" type="box" pos="-3.45 -2.2 2.35" size="0.05 0.05 2.35" rgba="0.25 0.35 0.60 1"/>
    <geom name="rack_3e_post_1_back" type="box" pos="-3.45 -1.2 2.35" size="0.05 0.05 2.35" rgba="0.25 0.35 0.60 1"/>
    <geom name="rack_3e_post_2_front" type="box" pos="-0.8333 -2.2 2.35" size="0.05 0.05 2.35" rgba="0.25 0.35 0.60 1"/>
    <geom name="rack_3e_post_2_back" type="box" pos="-0.8333 -1.2 2.35" size="0.05 0.05 2.35" rgba="0.25 0.35 0.60 1"/>
    <geom name="rack_3e_post_3_front" type="box" pos="1.8333 -2.2 2.35" size="0.05 0.05 2.35" rgba="0.25 0.35 0.60 1"/>
    <geom name="rack_3e_post_3_back" type="box" pos="1.8333 -1.2 2.35" size="0.05 0.05 2.35" rgba="0.25 0.35 0.60 1"/>
    <geom name="rack_3e_post_4_front" type="box" pos="4.45 -2.2 2.35" size="0.05 0.05 2.35" rgba="0.25 0.35 0.60 1"/>
    <geom name="rack_3e_post_4_back" type="box" pos="4.45 -1.2 2.35" size="0.05 0.05 2.35" rgba="0.25 0.35 0.60 1"/>
    <geom name="rack_3e_beam_1p5_front" type="box" pos="0.5 -2.225 1.44" size="4 0.025 0.06" rgba="0.90 0.45 0.10 1"/>
    <geom name="rack_3e_beam_1p5_back" type="box" pos="0.5 -1.175 1.44" size="4 0.025 0.06" rgba="0.90 0.45 0.10 1"/>
    <geom name="rack_3e_beam_3_front" type="box" pos="0.5 -2.225 2.94" size="4 0.025 0.06" rgba="0.90 0.45 0.10 1"/>
    <geom name="rack_3e_beam_3_back" type="box" pos="0.5 -1.175 2.94" size="4 0.025 0.06" rgba="0.90 0.45 0.10 1"/>
    <geom name="rack_3e_beam_4p7_front" type="box" pos="0.5 -2.225 4.64" size="4 0.025 0.06" rgba="0.90 0.45 0.10 1"/>
    <geom name="rack_3e_beam_4p7_back" type="box" pos="0.5 -1.175 4.64" size="4 0.025 0.06" rgba="0.90 0.45 0.10 1"/>
    <geom name="rack_3e_load_b1_l0_s1" type="box" pos="-2.7779 -1.6809 0.5493" size="0.5521 0.4479 0.5493" rgba="0.80 0.82 0.85 1"/>
    <geom name="rack_3e_load_b1_l0_s2" type="box" pos="-1.5065 -1.6797 0.5252" size="0.5743 0.4332 0.5252" rgba="0.80 0.82 0.85 1"/>
    <geom name="rack_3e_load_b1_l1_s1" type="box" pos="-2.7972 -1.6748 2.025" size="0.5882 0.4269 0.525" rgba="0.80 0.82 0.85 1"/>
    <geom name="rack_3e_load_b1_l1_s2" type="box" pos="-1.5254 -1.6715 2.1228" size="0.536 0.4466 0.6228" rgba="0.80 0.82 0.85 1"/>
    <geom name="rack_3e_load_b1_l2_s2" type="box" pos="-1.5414 -1.6654 3.6146" size="0.5189 0.4459 0.6146" rgba="0.72 0.58 0.40 1"/>
    <geom name="rack_3e_load_b2_l0_s1" type="box" pos="-0.1167 -1.7059 0.3293" size="0.571 0.4931 0.3293" rgba="0.80 0.82 0.85 1"/>
    <geom name="rack_3e_load_b2_l0_s2" type="box" pos="1.1196 -1.6997 0.5882" size="0.5285 0.482 0.5882" rgba="0.80 0.82 0.85 1"/>
    <geom name="rack_3e_load_b2_l1_s1" type="box" pos="-0.1191 -1.7413 2.1087" size="0.5627 0.4394 0.6087" rgba="0.80 0.82 0.85 1"/>
    <geom name="rack_3e_load_b2_l1_s2" type="box" pos="1.1201 -1.7241 2.0731" size="0.5774 0.4344 0.5731" rgba="0.72 0.58 0.40 1"/>
    <geom name="rack_3e_load_b2_l2_s1" type="box" pos="-0.1478 -1.7037 3.3038" size="0.5746 0.494 0.3038" rgba="0.80 0.82 0.85 1"/>
    <geom name="rack_3e_load_b2_l2_s2" type="box" pos="1.1352 -1.7 3.4172" size="0.5721 0.4999 0.4172" rgba="0.72 0.58 0.40 1"/>
    <geom name="rack_3e_load_b3_l0_s1" type="box" pos="2.4993 -1.6693 0.5064" size="0.5251 0.4052 0.5064" rgba="0.72 0.58 0.40 1"/>
    <geom name="rack_3e_load_b3_l1_s1" type="box" pos="2.4939 -1.6428 2.0874" size="0.5508 0.4373 0.5874" rgba="0.80 0.82 0.85 1"/>
    <geom name="rack_3e_load_b3_l1_s2" type="box" pos="3.7741 -1.7668 2.1034" size="0.5235 0.4203 0.6034" rgba="0.72 0.58 0.40 1"/>
    <geom name="rack_3e_load_b3_l2_s1" type="box" pos="2.5212 -1.7644 3.6012" size="0.5327 0.4286 0.6012" rgba="0.72 0.58 0.40 1"/>
    <!-- rack_4w: y 1.65 .. 2.75, x -15.0 .. -6.5, 6.2 m tall -->
    <geom name="rack_4w_post_1_front" type="box" pos="-14.95 1.7 3.1" size="0.05 0.05 3.1" rgba="0.25 0.35 0.60 1"/>
    <geom name="rack_4w_post_1_back" type="box" pos="-14.95 2.7 3.1" size="0.05 0.05 3.1" rgba="0.25 0.35 0.60 1"/>
    <geom name="rack_4w_post_2_front" type="box" pos="-12.1667 1.7 3.1" size="0.05 0.05 3.1" rgba="0.25 0.35 0.60 1"/>
    <geom name="rack_4w_post_2_back" type="box" pos="-12.1667 2.7 3.1" size="0.05 0.05 3.1" rgba="0.25 0.35 0.60 1"/>
    <geom name="rack_4w_post_3_front" type="box" pos="-9.3333 1.7 3.1" size="0.05 0.05 3.1" rgba="0.25 0.35 0.60 1"/>
    <geom name="rack_4w_post_3_back" type="box" pos="-9.3333 2.7 3.1" size="0.05 0.05 3.1" rgba="0.25 0.35 0.60 1"/>
    <geom name="rack_4w_post_4_front" type="box" pos="-6.55 1.7 3.1" size="0.05 0.05 3.1" rgba="0.25 0.35 0.60 1"/>
    <geom name="rack_4w_post_4_back" type="box" pos="-6.55 2.7 3.1" size="0.05 0.05 3.1" rgba="0.25 0.35 0.60 1"/>
    <geom name="rack_4w_beam_1p5_front" type="box" pos="-10.75 1.675 1.44" size="4.25 0.025 0.06" rgba="0.90 0.45 0.10 1"/>
    <geom name="rack_4w_beam_1p5_back" type="box" pos="-10.75 2.725 1.44" size="4.25 0.025 0.06" rgba="0.90 0.45 0.10 1"/>
    <geom name="rack_4w_beam_3_front" type="box" pos="-10.75 1.675 2.94" size="4.25 0.025 0.06" rgba="0.90 0.45 0.10 1"/>
    <geom name="rack_4w_beam_3_back" type="box" pos="-10.75 2.725 2.94" size="4.25 0.025 0.06" rgba="0.90 0.45 0.10 1"/>
    <geom name="rack_4w_beam_4p5_front" type="box" pos="-10.75 1.675 4.44" size="4.25 0.025 0.06" rgba="0.90 0.45 0.10 1"/>
    <geom name="rack_4w_beam_4p5_back" type="box" pos="-10.75 2.725 4.44" size="4.25 0.025 0.06" rgba="0.90 0.45 0.10 1"/>
    <geom name="rack_4w_beam_6p2_front" type="box" pos="-10.75 1.675 6.14" size="4.25 0.025 0.06" rgba="0.90 0.45 0.10 1"/>
    <geom name="rack_4w_beam_6p2_back" type="box" pos="-10.75 2.725 6.14" size="4.25 0.025 0.06" rgba="0.90 0.45 0.10 1"/>
    <geom name="rack_4w_load_b1_l0_s1" type="box" pos="-14.2438 2.208 0.432" size="0.5789 0.4739 0.432" rgba="0.72 0.58 0.40 1"/>
    <geom name="rack_4w_load_b1_l0_s2" type="box" pos="-12.8938 2.1437 0.3676" size="0.5582 0.4167 0.3676" rgba="0.72 0.58 0.40 1"/>
    <geom name="rack_4w_load_b1_l1_s1" type="box" pos="-14.2392 2.1965 1.978" size="0.566 0.4759 0.478" rgba="0.72 0.58 0.40 1"/>
    <geom name="rack_4w_load_b1_l2_s1" type="box" pos="-14.2448 2.2103 3.5884" size="0.5932 0.4258 0.5884" rgba="0.80 0.82 0.85 1"/>
    <geom name="rack_4w_load_b1_l2_s2" type="box" pos="-12.8727 2.1637 3.5444" size="0.5713 0.421 0.5444" rgba="0.72 0.58 0.40 1"/>
    <geom name="rack_4w_load_b1_l3_s1" type="box" pos="-14.2516 2.2129 5.0804" size="0.5274 0.4503 0.5804" rgba="0.72 0.58 0.40 1"/>
    <geom name="rack_4w_load_b2_l0_s1" type="box" pos="-11.4246 2.1786 0.5647" size="0.5712 0.4432 0.5647" rgba="0.72 0.58 0.40 1"/>
    <geom name="rack_4w_load_b2_l1_s1" type="box" pos="-11.4151 2.1999 1.8238" size="0.5427 0.4968 0.3238" rgba="0.80 0.82 0.85 1"/>
    <geom name="rack_4w_load_b2_l1_s2" type="box" pos="-10.0818 2.1384 1.9698" size="0.5271 0.4109 0.4698" rgba="0.80 0.82 0.85 1"/>
    <geom name="rack_4w_load_b2_l2_s2" type="box" pos="-10.0459 2.1913 3.5525" size="0.5474 0.4895 0.5525" rgba="0.72 0.58 0.40 1"/>
    <geom name="rack_4w_load_b2_l3_s1" type="box" pos="-11.4081 2.1861 4.8416" size="0.5826 0.4646 0.3416" rgba="0.72 0.58 0.40 1"/>
    <geom name="rack_4w_load_b2_l3_s2" type="box" pos="-10.0508 2.164 5.1067" size="0.5672 0.4099 0.6067" rgba="0.72 0.58 0.40 1"/>
    <geom name="rack_4w_load_b3_l0_s1" type="box" pos="-8.6064 2.1607 0.4497" size="0.5832 0.401 0.4497" rgba="0.72 0.58 0.40 1"/>
    <geom name="rack_4w_load_b3_l0_s2" type="box" pos="-7.2723 2.1613 0.6122" size="0.5337 0.4235 0.6122" rgba="0.80 0.82 0.85 1"/>
    <geom name="rack_4w_load_b3_l1_s1" type="box" pos="-8.6309 2.2034 1.8264" size="0.5959 0.4885 0.3264" rgba="0.72 0.58 0.40 1"/>
    <geom name="rack_4w_load_b3_l1_s2" type="box" pos="-7.2872 2.1687 1.9367" size="0.5306 0.4034 0.4367" rgba="0.80 0.82 0.85 1"/>
    <geom name="rack_4w_load_b3_l2_s1" type="box" pos="-8.625 2.1866 3.4611" size="0.5995 0.4845 0.4611" rgba="0.72 0.58 0.40 1"/>
    <geom name="rack_4w_load_b3_l2_s2" type="box" pos="-7.287 2.2406 3.3959" size="0.5385 0.4221 0.3959" rgba="0.80 0.82 0.85 1"/>
    <geom name="rack_4w_load_b3_l3_s1" type="box" pos="-8.6291 2.2193 5.1083" size="0.586 0.4417 0.6083" rgba="0.72 0.58 0.40 1"/>
    <geom name="rack_4w_load_b3_l3_s2" type="box" pos="-7.2994 2.1932 5.0307" size="0.5959 0.4596 0.5307" rgba="0.72 0.58 0.40 1"/>
    <!-- rack_4e: y 1.65 .. 2.75, x -3.5 .. 4.5, 3.2 m tall -->
    <geom name="rack_4e_post_1_front" type="box" pos="-3.45 1.7 1.6" size="0.05 0.05 1.6" rgba="0.25 0.35 0.60 1"/>
    <geom name="rack_4e_post_1_back" type="box" pos="-3.45 2.7 1.6" size="0.05 0.05 1.6" rgba="0.25 0.35 0.60 1"/>
    <geom name="rack_4e_post_2_front" type="box" pos="-0.8333 1.7 1.6" size="0.05 0.05 1.6" rgba="0.25 0.35 0.60 1"/>
    <geom name="rack_4e_post_2_back" type="box" pos="-0.8333 2.7 1.6" size="0.05 0.05 1.6" rgba="0.25 0.35 0.60 1"/>
    <geom name="rack_4e_post_3_front" type="box" pos="1.8333 1.7 1.6" size="0.05 0.05 1.6" rgba="0.25 0.35 0.60 1"/>
    <geom name="rack_4e_post_3_back" type="box" pos="1.8333 2.7 1.6" size="0.05 0.05 1.6" rgba="0.25 0.35 0.60 1"/>
    <geom name="rack_4e_post_4_front" type="box" pos="4.45 1.7 1.6" size="0.05 0.05 1.6" rgba="0.25 0.35 0.60 1"/>
    <geom name="rack_4e_post_4_back" type="box" pos="4.45 2.7 1.6" size="0.05 0.05 1.6" rgba="0.25 0.35 0.60 1"/>
    <geom name="rack_4e_beam_1p5_front" type="box" pos="0.5 1.675 1.44" size="4 0.025 0.06" rgba="0.90 0.45 0.10 1"/>
    <geom name="rack_4e_beam_1p5_back" type="box" pos="0.5 2.725 1.44" size="4 0.025 0.06" rgba="0.90 0.45 0.10 1"/>
    <geom name="rack_4e_beam_3p2_front" type="box" pos="0.5 1.675 3.14" size="4 0.025 0.06" rgba="0.90 0.45 0.10 1"/>
    <geom name="rack_4e_beam_3p2_back" type="box" pos="0.5 2.725 3.14" size="4 0.025 0.06" rgba="0.90 0.45 0.10 1"/>
    <geom name="rack_4e_load_b1_l0_s1" type="box" pos="-2.7478 2.2266 0.6028" size="0.5218 0.4733 0.6028" rgba="0.72 0.58 0.40 1"/>
    <geom name="rack_4e_load_b1_l1_s1" type="box" pos="-2.7728 2.231 2.0727" size="0.5498 0.4312 0.5727" rgba="0.72 0.58 0.40 1"/>
    <geom name="rack_4e_load_b1_l1_s2" type="box" pos="-1.5378 2.1853 2.0877" size="0.581 0.4081 0.5877" rgba="0.80 0.82 0.85 1"/>
    <geom name="rack_4e_load_b2_l0_s1" type="box" pos="-0.1503 2.2115 0.4405" size="0.5844 0.4822 0.4405" rgba="0.72 0.58 0.40 1"/>
    <geom name="rack_4e_load_b2_l0_s2" type="box" pos="1.1442 2.1804 0.5396" size="0.5853 0.4446 0.5396" rgba="0.72 0.58 0.40 1"/>
    <geom name="rack_4e_load_b2_l1_s2" type="box" pos="1.1577 2.1108 1.8203" size="0.5391 0.4041 0.3203" rgba="0.72 0.58 0.40 1"/>
    <geom name="rack_4e_load_b3_l0_s1" type="box" pos="2.5364 2.1699 0.6112" size="0.5331 0.4339 0.6112" rgba="0.80 0.82 0.85 1"/>
    <geom name="rack_4e_load_b3_l1_s1" type="box" pos="2.538 2.2311 1.9936" size="0.5374 0.4297 0.4936" rgba="0.80 0.82 0.85 1"/>
    <geom name="rack_4e_load_b3_l1_s2" type="box" pos="3.7904 2.2385 1.9514" size="0.5843 0.4107 0.4514" rgba="0.72 0.58 0.40 1"/>
    <!-- rack_5w: y 5.55 .. 6.65, x -15.0 .. -6.5, 4.7 m tall -->
    <geom name="rack_5w_post_1_front" type="box" pos="-14.95 5.6 2.35" size="0.05 0.05 2.35" rgba="0.25 0.35 0.60 1"/>
    <geom name="rack_5w_post_1_back" type="box" pos="-14.95 6.6 2.35" size="0.05 0.05 2.35" rgba="0.25 0.35 0.60 1"/>
    <geom name="rack_5w_post_2_front" type="box" pos="-12.1667 5.6 2.35" size="0.05 0.05 2.35" rgba="0.25 0.35 0.60 1"/>
    <geom name="rack_5w_post_2_back" type="box" pos="-12.1667 6.6 2.35" size="0.05 0.05 2.35" rgba="0.25 0.35 0.60 1"/>
    <geom name="rack_5w_post_3_front" type="box" pos="-9.3333 5.6 2.35" size="0.05 0.05 2.35" rgba="0.25 0.35 0.60 1"/>
    <geom name="rack_5w_post_3_back" type="box" pos="-9.3333 6.6 2.35" size="0.05 0.05 2.35" rgba="0.25 0.35 0.60 1"/>
    <geom name="rack_5w_post_4_front" type="box" pos="-6.55 5.6 2.35" size="0.05 0.05 2.35" rgba="0.25 0.35 0.60 1"/>
    <geom name="rack_5w_post_4_back" type="box" pos="-6.55 6.6 2.35" size="0.05 0.05 2.35" rgba="0.25 0.35 0.60 1"/>
    <geom name="rack_5w_beam_1p5_front" type="box" pos="-10.75 5.575 1.44" size="4.25 0.025 0.06" rgba="0.90 0.45 0.10 1"/>
    <geom name="rack_5w_beam_1p5_back" type="box" pos="-10.75 6.625 1.44" size="4.25 0.025 0.06" rgba="0.90 0.45 0.10 1"/>
    <geom name="rack_5w_beam_3_front" type="box" pos="-10.75 5.575 2.94" size="4.25 0.025 0.06" rgba="0.90 0.45 0.10 1"/>
    <geom name="rack_5w_beam_3_back" type="box" pos="-10.75 6.625 2.94" size="4.25 0.025 0.06" rgba="0.90 0.45 0.10 1"/>
    <geom name="rack_5w_beam_4p7_front" type="box" pos="-10.75 5.575 4.64" size="4.25 0.025 0.06" rgba="0.90 0.45 0.10 1"/>
    <geom name="rack_5w_beam_4p7_back" type="box" pos="-10.75 6.625 4.64" size="4.25 0.025 0.06" rgba="0.90 0.45 0.10 1"/>
    <geom name="rack_5w_load_b1_l0_s1" type="box" pos="-14.2103 6.0994 0.3028" size="0.5315 0.4133 0.3028" rgba="0.80 0.82 0.85 1"/>
    <geom name="rack_5w_load_b1_l0_s2" type="box" pos="-12.9084 6.1552 0.4498" size="0.5481 0.4236 0.4498" rgba="0.80 0.82 0.85 1"/>
    <geom name="rack_5w_load_b1_l2_s1" type="box" pos="-14.2553 6.1102 3.4059" size="0.5815 0.4034 0.4059" rgba="0.72 0.58 0.40 1"/>
    <geom name="rack_5w_load_b1_l2_s2" type="box" pos="-12.9016 6.0261 3.462" size="0.5259 0.4084 0.462" rgba="0.80 0.82 0.85 1"/>
    <geom name="rack_5w_load_b2_l0_s1" type="box" pos="-11.4554 6.1422 0.3764" size="0.587 0.4461 0.3764" rgba="0.80 0.82 0.85 1"/>
    <geom name="rack_5w_load_b2_l0_s2" type="box" pos="-10.0894 6.0934 0.4842" size="0.5502 0.4841 0.4842" rgba="0.72 0.58 0.40 1"/>
    <geom name="rack_5w_load_b2_l1_s1" type="box" pos="-11.437 6.0569 1.8914" size="0.5805 0.4186 0.3914" rgba="0.80 0.82 0.85 1"/>
    <geom name="rack_5w_load_b2_l2_s2" type="box" pos="-10.0651 6.072 3.4508" size="0.5816 0.465 0.4508" rgba="0.72 0.58 0.40 1"/>
    <geom name="rack_5w_load_b3_l0_s2" type="box" pos="-7.2504 6.0921 0.3954" size="0.5386 0.4914 0.3954" rgba="0.72 0.58 0.40 1"/>
    <geom name="rack_5w_load_b3_l1_s2" type="box" pos="-7.2892 6.1023 1.8578" size="0.5379 0.4075 0.3578" rgba="0.80 0.82 0.85 1"/>
    <geom name="rack_5w_load_b3_l2_s1" type="box" pos="-8.5858 6.1172 3.5015" size="0.5417 0.4106 0.5015" rgba="0.72 0.58 0.40 1"/>
    <!-- rack_5e: y 5.55 .. 6.65, x -3.5 .. 4.5, 6.2 m tall -->
    <geom name="rack_5e_post_1_front" type="box" pos="-3.45 5.6 3.1" size="0.05 0.05 3.1" rgba="0.25 0.35 0.60 1"/>
    <geom name="rack_5e_post_1_back" type="box" pos="-3.45 6.6 3.1" size="0.05 0.05 3.1" rgba="0.25 0.35 0.60 1"/>
    <geom name="rack_5e_post_2_front" type="box" pos="-0.8333 5.6 3.1" size="0.05 0.05 3.1" rgba="0.25 0.35 0.60 1"/>
    <geom name="rack_5e_post_2_back" type="box" pos="-0.8333 6.6 3.1" size="0.05 0.05 3.1" rgba="0.25 0.35 0.60 1"/>
    <geom name="rack_5e_post_3_front" type="box" pos="1.8333 5.6 3.1" size="0.05 0.05 3.1" rgba="0.25 0.35 0.60 1"/>
    <geom name="rack_5e_post_3_back" type="box" pos="1.8333 6.6 3.1" size="0.05 0.05 3.1" rgba="0.25 0.35 0.60 1"/>
    <geom name="rack_5e_post_4_front" type="box" pos="4.45 5.6 3.1" size="0.05 0.05 3.1" rgba="0.25 0.35 0.60 1"/>
    <geom name="rack_5e_post_4_back" type="box" pos="4.45 6.6 3.1" size="0.05 0.05 3.1" rgba="0.25 0.35 0.60 1"/>
    <geom name="rack_5e_beam_1p5_front" type="box" pos="0.5 5.575 1.44" size="4 0.025 0.06" rgba="0.90 0.45 0.10 1"/>
    <geom name="rack_5e_beam_1p5_back" type="box" pos="0.5 6.625 1.44" size="4 0.025 0.06" rgba="0.90 0.45 0.10 1"/>
    <geom name="rack_5e_beam_3_front" type="box" pos="0.5 5.575 2.94" size="4 0.025 0.06" rgba="0.90 0.45 0.10 1"/>
    <geom name="rack_5e_beam_3_back" type="box" pos="0.5 6.625 2.94" size="4 0.025 0.06" rgba="0.90 0.45 0.10 1"/>
    <geom name="rack_5e_beam_4p5_front" type="box" pos="0.5 5.575 4.44" size="4 0.025 0.06" rgba="0.90 0.45 0.10 1"/>
    <geom name="rack_5e_beam_4p5_back" type="box" pos="0.5 6.625 4.44" size="4 0.025 0.06" rgba="0.90 0.45 0.10 1"/>
    <geom name="rack_5e_beam_6p2_front" type="box" pos="0.5 5.575 6.14" size="4 0.025 0.06" rgba="0.90 0.45 0.10 1"/>
    <geom name="rack_5e_beam_6p2_back" type="box" pos="0.5 6.625 6.14" size="4 0.025 0.06" rgba="0.90 0.45 0.10 1"/>
    <geom name="rack_5e_load_b1_l0_s1" type="box" pos="-2.7408 6.1447 0.597" size="0.5859 0.4038 0.597" rgba="0.72 0.58 0.40 1"/>
    <geom name="rack_5e_load_b1_l0_s2" type="box" pos="-1.5202 6.068 0.3102" size="0.5585 0.4621 0.3102" rgba="0.72 0.58 0.40 1"/>
    <geom name="rack_5e_load_b1_l1_s1" type="box" pos="-2.7948 6.1061 2.0077" size="0.5844 0.4395 0.5077" rgba="0.72 0.58 0.40 1"/>
    <geom name="rack_5e_load_b1_l1_s2" type="box" pos="-1.5262 6.1004 1.9358" size="0.5593 0.4988 0.4358" rgba="0.72 0.58 0.40 1"/>
    <geom name="rack_5e_load_b1_l2_s1" type="box" pos="-2.7794 6.1425 3.6239" size="0.5467 0.4416 0.6239" rgba="0.72 0.58 0.40 1"/>
    <geom name="rack_5e_load_b1_l2_s2" type="box" pos="-1.5182 6.0992 3.3509" size="0.5599 0.4942 0.3509" rgba="0.72 0.58 0.40 1"/>
    <geom name="rack_5e_load_b1_l3_s1" type="box" pos="-2.7479 6.0636 4.8048" size="0.5587 0.4461 0.3048" rgba="0.80 0.82 0.85 1"/>
    <geom name="rack_5e_load_b2_l0_s1" type="box" pos="-0.1373 6.1035 0.3558" size="0.5702 0.4927 0.3558" rgba="0.72 0.58 0.40 1"/>
    <geom name="rack_5e_load_b2_l0_s2" type="box" pos="1.1672 6.0983 0.5616" size="0.5609 0.4109 0.5616" rgba="0.72 0.58 0.40 1"/>
    <geom name="rack_5e_load_b2_l1_s1" type="box" pos="-0.1691 6.0968 1.9975" size="0.5372 0.4913 0.4975" rgba="0.80 0.82 0.85 1"/>
    <geom name="rack_5e_load_b2_l1_s2" type="box" pos="1.1489 6.0881 2.0554" size="0.5322 0.4825 0.5554" rgba="0.72 0.58 0.40 1"/>
    <geom name="rack_5e_load_b2_l2_s1" type="box" pos="-0.1599 6.1069 3.3136" size="0.5539 0.4473 0.3136" rgba="0.80 0.82 0.85 1"/>
    <geom name="rack_5e_load_b2_l3_s1" type="box" pos="-0.1134 6.0887 5.0873" size="0.5888 0.4816 0.5873" rgba="0.80 0.82 0.85 1"/>
    <geom name="rack_5e_load_b3_l0_s1" type="box" pos="2.5185 6.1114 0.3995" size="0.5803 0.455 0.3995" rgba="0.72 0.58 0.40 1"/>
    <geom name="rack_5e_load_b3_l0_s2" type="box" pos="3.7642 6.1005 0.3581" size="0.5705 0.4367 0.3581" rgba="0.72 0.58 0.40 1"/>
    <geom name="rack_5e_load_b3_l1_s1" type="box" pos="2.4966 6.1132 1.9489" size="0.5525 0.4764 0.4489" rgba="0.72 0.58 0.40 1"/>
    <geom name="rack_5e_load_b3_l1_s2" type="box" pos="3.7449 6.0827 2.0607" size="0.5591 0.4359 0.5607" rgba="0.80 0.82 0.85 1"/>
    <geom name="rack_5e_load_b3_l2_s1" type="box" pos="2.5207 6.1429 3.5527" size="0.5861 0.4082 0.5527" rgba="0.80 0.82 0.85 1"/>
    <geom name="rack_5e_load_b3_l3_s1" type="box" pos="2.5217 6.0795 4.8216" size="0.5221 0.4784 0.3216" rgba="0.80 0.82 0.85 1"/>
    <geom name="rack_5e_load_b3_l3_s2" type="box" pos="3.7525 6.1 5.1109" size="0.528 0.4982 0.6109" rgba="0.72 0.58 0.40 1"/>

    <!-- roof columns (0.3 m radius): two in the cross aisle on rack lines, three along the north wall, -->
    <!-- two in -->
    <!-- the loading area -->
    <geom name="column_1" type="cylinder" pos="-5 -9.5 3.5" size="0.3 3.5" rgba="0.70 0.70 0.72 1"/>
    <geom name="column_2" type="cylinder" pos="-5 -1.7 3.5" size="0.3 3.5" rgba="0.70 0.70 0.72 1"/>
    <geom name="column_3" type="cylinder" pos="-12 10.5 3.5" size="0.3 3.5" rgba="0.70 0.70 0.72 1"/>
    <geom name="column_4" type="cylinder" pos="0 10.5 3.5" size="0.3 3.5" rgba="0.70 0.70 0.72 1"/>
    <geom name="column_5" type="cylinder" pos="12 10.5 3.5" size="0.3 3.5" rgba="0.70 0.70 0.72 1"/>
    <geom name="column_6" type="cylinder" pos="12 -5 3.5" size="0.3 3.5" rgba="0.70 0.70 0.72 1"/>
    <geom name="column_7" type="cylinder" pos="12 3 3.5" size="0.3 3.5" rgba="0.70 0.70 0.72 1"/>

    <!-- loading area (x 7 .. 18): pallets staged in front of the docks, a forklift, a site office, empty -->
    <!-- pallets -->
    <geom name="staged_pallet_1" type="box" pos="14 -9 0.075" size="0.6 0.5 0.075" rgba="0.60 0.48 0.30 1"/>
    <geom name="staged_load_1" type="box" pos="14 -9 0.8588" size="0.55 0.45 0.7088" rgba="0.72 0.58 0.40 1"/>
    <geom name="staged_pallet_2" type="box" pos="15.6 -9 0.075" size="0.6 0.5 0.075" rgba="0.60 0.48 0.30 1"/>
    <geom name="staged_load_2" type="box" pos="15.6 -9 0.5795" size="0.55 0.45 0.4295" rgba="0.80 0.82 0.85 1"/>
    <geom name="staged_pallet_3" type="box" pos="14 -7 0.075" size="0.6 0.5 0.075" rgba="0.60 0.48 0.30 1"/>
    <geom name="staged_load_3" type="box" pos="14 -7 0.8247" size="0.55 0.45 0.6747" rgba="0.80 0.82 0.85 1"/>
    <geom name="staged_pallet_4" type="box" pos="14 -4 0.075" size="0.6 0.5 0.075" rgba="0.60 0.48 0.30 1"/>
    <geom name="staged_load_4" type="box" pos="14 -4 0.6214" size="0.55 0.45 0.4714" rgba="0.80 0.82 0.85 1"/>
    <geom name="staged_pallet_5" type="box" pos="15.6 -3 0.075" size="0.6 0.5 0.075" rgba="0.60 0.48 0.30 1"/>
    <geom name="staged_load_5" type="box" pos="15.6 -3 0.9573" size="0.55 0.45 0.8073" rgba="0.80 0.82 0.85 1"/>
    <geom name="staged_pallet_6" type="box" pos="14.2 1.2 0.075" size="0.6 0.5 0.075" rgba="0.60 0.48 0.30 1"/>
    <geom name="staged_load_6" type="box" pos="14.2 1.2 0.6146" size="0.55 0.45 0.4646" rgba="0.80 0.82 0.85 1"/>
    <geom name="staged_pallet_7" type="box" pos="15.8 2.6 0.075" size="0.6 0.5 0.075" rgba="0.60 0.48 0.30 1"/>
    <geom name="staged_load_7" type="box" pos="15.8 2.6 0.6437" size="0.55 0.45 0.4937" rgba="0.80 0.82 0.85 1"/>
    <geom name="staged_pallet_8" type="box" pos="14.2 3.4 0.075" size="0.6 0.5 0.075" rgba="0.60 0.48 0.30 1"/>
    <geom name="staged_load_8" type="box" pos="14.2 3.4 0.8271" size="0.55 0.45 0.6771" rgba="0.72 0.58 0.40 1"/>
    <geom name="empty_pallet_stack" type="box" pos="9.1 -11.3 0.8" size="0.6 0.5 0.8" rgba="0.60 0.48 0.30 1"/>
    <geom name="forklift_body" type="box" pos="12.3 6.55 0.65" size="1.1 0.55 0.65" rgba="0.95 0.75 0.10 1"/>
    <geom name="forklift_mast" type="box" pos="11.025 6.55 1.15" size="0.075 0.45 1.15" rgba="0.2 0.2 0.2 1"/>
    <geom name="forklift_guard" type="box" pos="12.5 6.55 2.14" size="0.7 0.5 0.04" rgba="0.2 0.2 0.2 1"/>
    <geom name="site_office" type="box" pos="15.5 10.25 1.4" size="2.5 1.75 1.4" rgba="0.85 0.85 0.80 1"/>
    <geom name="site_office_door" type="box" pos="14.95 8.475 1.05" size="0.45 0.025 1.05" rgba="0.50 0.40 0.30 1"/>
    <geom name="charging_station" type="box" pos="-17.8 9.75 0.7" size="0.2 0.75 0.7" rgba="0.3 0.3 0.3 1"/>
  </worldbody>
</mujoco>
