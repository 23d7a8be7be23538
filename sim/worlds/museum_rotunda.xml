<mujoco model="museum_rotunda">
  <!-- nodlab static world (held-out validation): a museum floor, a round hall (the rotunda, r 8.0 m, ceiling 7.0 m) -->
  <!-- ringed by twelve columns, inside a 3.0 m ring gallery (r 8.3 .. 11.3 m, ceiling 4.0 m), with an entrance hall -->
  <!-- south of the gallery. Curved walls are 72 flat segments of 5 degrees each (0.7 m long on the rotunda's wall, -->
  <!-- 1.0 m on the gallery's outer wall), so a scan line sees them as smooth curves. Paintings, display cases and -->
  <!-- benches in the gallery but for a plain 100 degree arc; columns, a cornice and a statue in the rotunda. -->
  <!-- Origin at the rotunda's centre; floor z = 0. Static geometry only; the vehicle is added by the simulator. -->
  <compiler angle="radian"/>

  <worldbody>
    <light name="light_museum_key" directional="true" castshadow="false" pos="0 0 20" dir="0.3 0.2 -1" diffuse="0.7 0.7 0.7" specular="0.1 0.1 0.1"/>
    <light name="light_museum_fill" directional="true" castshadow="false" pos="0 0 20" dir="-0.4 -0.3 -1" diffuse="0.3 0.3 0.3" specular="0.1 0.1 0.1"/>
    <!-- floor (top face z = 0); gallery and entrance hall ceilings z = 4.0; the rotunda's ceiling z = 7.0 -->
    <geom name="floor" type="plane" pos="0 -4 0" size="16 20 0.1" rgba="0.55 0.50 0.44 1"/>
    <!-- rotunda wall: inner face r = 8.0, 0.3 m thick, 72 segments of 5 degrees, up to the rotunda's ceiling; -->
    <!-- doorways 20 degrees wide (2.8 m) x 2.6 m at azimuths 135 and 315 degrees (from +x, anticlockwise) -->
    <geom name="wall_rotunda_seg0" type="box" pos="8.142 0.3555 3.5" size="0.15 0.3724 3.5" euler="0 0 0.04363" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_rotunda_seg1" type="box" pos="8.08 1.064 3.5" size="0.15 0.3724 3.5" euler="0 0 0.13090" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_rotunda_seg2" type="box" pos="7.957 1.764 3.5" size="0.15 0.3724 3.5" euler="0 0 0.21817" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_rotunda_seg3" type="box" pos="7.773 2.451 3.5" size="0.15 0.3724 3.5" euler="0 0 0.30543" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_rotunda_seg4" type="box" pos="7.53 3.119 3.5" size="0.15 0.3724 3.5" euler="0 0 0.39270" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_rotunda_seg5" type="box" pos="7.229 3.763 3.5" size="0.15 0.3724 3.5" euler="0 0 0.47997" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_rotunda_seg6" type="box" pos="6.874 4.379 3.5" size="0.15 0.3724 3.5" euler="0 0 0.56723" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_rotunda_seg7" type="box" pos="6.466 4.961 3.5" size="0.15 0.3724 3.5" euler="0 0 0.65450" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_rotunda_seg8" type="box" pos="6.009 5.506 3.5" size="0.15 0.3724 3.5" euler="0 0 0.74176" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_rotunda_seg9" type="box" pos="5.506 6.009 3.5" size="0.15 0.3724 3.5" euler="0 0 0.82903" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_rotunda_seg10" type="box" pos="4.961 6.466 3.5" size="0.15 0.3724 3.5" euler="0 0 0.91630" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_rotunda_seg11" type="box" pos="4.379 6.874 3.5" size="0.15 0.3724 3.5" euler="0 0 1.00356" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_rotunda_seg12" type="box" pos="3.763 7.229 3.5" size="0.15 0.3724 3.5" euler="0 0 1.09083" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_rotunda_seg13" type="box" pos="3.119 7.53 3.5" size="0.15 0.3724 3.5" euler="0 0 1.17810" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_rotunda_seg14" type="box" pos="2.451 7.773 3.5" size="0.15 0.3724 3.5" euler="0 0 1.26536" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_rotunda_seg15" type="box" pos="1.764 7.957 3.5" size="0.15 0.3724 3.5" euler="0 0 1.35263" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_rotunda_seg16" type="box" pos="1.064 8.08 3.5" size="0.15 0.3724 3.5" euler="0 0 1.43990" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_rotunda_seg17" type="box" pos="0.3555 8.142 3.5" size="0.15 0.3724 3.5" euler="0 0 1.52716" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_rotunda_seg18" type="box" pos="-0.3555 8.142 3.5" size="0.15 0.3724 3.5" euler="0 0 1.61443" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_rotunda_seg19" type="box" pos="-1.064 8.08 3.5" size="0.15 0.3724 3.5" euler="0 0 1.70170" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_rotunda_seg20" type="box" pos="-1.764 7.957 3.5" size="0.15 0.3724 3.5" euler="0 0 1.78896" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_rotunda_seg21" type="box" pos="-2.451 7.773 3.5" size="0.15 0.3724 3.5" euler="0 0 1.87623" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_rotunda_seg22" type="box" pos="-3.119 7.53 3.5" size="0.15 0.3724 3.5" euler="0 0 1.96350" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_rotunda_seg23" type="box" pos="-3.763 7.229 3.5" size="0.15 0.3724 3.5" euler="0 0 2.05076" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_rotunda_seg24" type="box" pos="-4.379 6.874 3.5" size="0.15 0.3724 3.5" euler="0 0 2.13803" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_rotunda_lintel25" type="box" pos="-4.961 6.466 4.8" size="0.15 0.3724 2.2" euler="0 0 2.22529" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_rotunda_lintel26" type="box" pos="-5.506 6.009 4.8" size="0.15 0.3724 2.2" euler="0 0 2.31256" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_rotunda_lintel27" type="box" pos="-6.009 5.506 4.8" size="0.15 0.3724 2.2" euler="0 0 2.39983" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_rotunda_lintel28" type="box" pos="-6.466 4.961 4.8" size="0.15 0.3724 2.2" euler="0 0 2.48709" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_rotunda_seg29" type="box" pos="-6.874 4.379 3.5" size="0.15 0.3724 3.5" euler="0 0 2.57436" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_rotunda_seg30" type="box" pos="-7.229 3.763 3.5" size="0.15 0.3724 3.5" euler="0 0 2.66163" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_rotunda_seg31" type="box" pos="-7.53 3.119 3.5" size="0.15 0.3724 3.5" euler="0 0 2.74889" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_rotunda_seg32" type="box" pos="-7.773 2.451 3.5" size="0.15 0.3724 3.5" euler="0 0 2.83616" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_rotunda_seg33" type="box" pos="-7.957 1.764 3.5" size="0.15 0.3724 3.5" euler="0 0 2.92343" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_rotunda_seg34" type="box" pos="-8.08 1.064 3.5" size="0.15 0.3724 3.5" euler="0 0 3.01069" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_rotunda_seg35" type="box" pos="-8.142 0.3555 3.5" size="0.15 0.3724 3.5" euler="0 0 3.09796" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_rotunda_seg36" type="box" pos="-8.142 -0.3555 3.5" size="0.15 0.3724 3.5" euler="0 0 3.18523" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_rotunda_seg37" type="box" pos="-8.08 -1.064 3.5" size="0.15 0.3724 3.5" euler="0 0 3.27249" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_rotunda_seg38" type="box" pos="-7.957 -1.764 3.5" size="0.15 0.3724 3.5" euler="0 0 3.35976" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_rotunda_seg39" type="box" pos="-7.773 -2.451 3.5" size="0.15 0.3724 3.5" euler="0 0 3.44703" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_rotunda_seg40" type="box" pos="-7.53 -3.119 3.5" size="0.15 0.3724 3.5" euler="0 0 3.53429" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_rotunda_seg41" type="box" pos="-7.229 -3.763 3.5" size="0.15 0.3724 3.5" euler="0 0 3.62156" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_rotunda_seg42" type="box" pos="-6.874 -4.379 3.5" size="0.15 0.3724 3.5" euler="0 0 3.70882" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_rotunda_seg43" type="box" pos="-6.466 -4.961 3.5" size="0.15 0.3724 3.5" euler="0 0 3.79609" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_rotunda_seg44" type="box" pos="-6.009 -5.506 3.5" size="0.15 0.3724 3.5" euler="0 0 3.88336" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_rotunda_seg45" type="box" pos="-5.506 -6.009 3.5" size="0.15 0.3724 3.5" euler="0 0 3.97062" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_rotunda_seg46" type="box" pos="-4.961 -6.466 3.5" size="0.15 0.3724 3.5" euler="0 0 4.05789" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_rotunda_seg47" type="box" pos="-4.379 -6.874 3.5" size="0.15 0.3724 3.5" euler="0 0 4.14516" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_rotunda_seg48" type="box" pos="-3.763 -7.229 3.5" size="0.15 0.3724 3.5" euler="0 0 4.23242" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_rotunda_seg49" type="box" pos="-3.119 -7.53 3.5" size="0.15 0.3724 3.5" euler="0 0 4.31969" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_rotunda_seg50" type="box" pos="-2.451 -7.773 3.5" size="0.15 0.3724 3.5" euler="0 0 4.40696" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_rotunda_seg51" type="box" pos="-1.764 -7.957 3.5" size="0.15 0.3724 3.5" euler="0 0 4.49422" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_rotunda_seg52" type="box" pos="-1.064 -8.08 3.5" size="0.15 0.3724 3.5" euler="0 0 4.58149" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_rotunda_seg53" type="box" pos="-0.3555 -8.142 3.5" size="0.15 0.3724 3.5" euler="0 0 4.66876" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_rotunda_seg54" type="box" pos="0.3555 -8.142 3.5" size="0.15 0.3724 3.5" euler="0 0 4.75602" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_rotunda_seg55" type="box" pos="1.064 -8.08 3.5" size="0.15 0.3724 3.5" euler="0 0 4.84329" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_rotunda_seg56" type="box" pos="1.764 -7.957 3.5" size="0.15 0.3724 3.5" euler="0 0 4.93056" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_rotunda_seg57" type="box" pos="2.451 -7.773 3.5" size="0.15 0.3724 3.5" euler="0 0 5.01782" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_rotunda_seg58" type="box" pos="3.119 -7.53 3.5" size="0.15 0.3724 3.5" euler="0 0 5.10509" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_rotunda_seg59" type="box" pos="3.763 -7.229 3.5" size="0.15 0.3724 3.5" euler="0 0 5.19235" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_rotunda_seg60" type="box" pos="4.379 -6.874 3.5" size="0.15 0.3724 3.5" euler="0 0 5.27962" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_rotunda_lintel61" type="box" pos="4.961 -6.466 4.8" size="0.15 0.3724 2.2" euler="0 0 5.36689" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_rotunda_lintel62" type="box" pos="5.506 -6.009 4.8" size="0.15 0.3724 2.2" euler="0 0 5.45415" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_rotunda_lintel63" type="box" pos="6.009 -5.506 4.8" size="0.15 0.3724 2.2" euler="0 0 5.54142" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_rotunda_lintel64" type="box" pos="6.466 -4.961 4.8" size="0.15 0.3724 2.2" euler="0 0 5.62869" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_rotunda_seg65" type="box" pos="6.874 -4.379 3.5" size="0.15 0.3724 3.5" euler="0 0 5.71595" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_rotunda_seg66" type="box" pos="7.229 -3.763 3.5" size="0.15 0.3724 3.5" euler="0 0 5.80322" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_rotunda_seg67" type="box" pos="7.53 -3.119 3.5" size="0.15 0.3724 3.5" euler="0 0 5.89049" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_rotunda_seg68" type="box" pos="7.773 -2.451 3.5" size="0.15 0.3724 3.5" euler="0 0 5.97775" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_rotunda_seg69" type="box" pos="7.957 -1.764 3.5" size="0.15 0.3724 3.5" euler="0 0 6.06502" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_rotunda_seg70" type="box" pos="8.08 -1.064 3.5" size="0.15 0.3724 3.5" euler="0 0 6.15229" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_rotunda_seg71" type="box" pos="8.142 -0.3555 3.5" size="0.15 0.3724 3.5" euler="0 0 6.23955" rgba="0.86 0.82 0.74 1"/>
    <geom name="ceiling_rotunda" type="cylinder" pos="0 0 7.05" size="8.4 0.05" rgba="0.93 0.92 0.90 1"/>
    <!-- a cornice ring round the rotunda at z = 4.2 .. 4.5, 0.25 m proud of the wall -->
    <geom name="cornice_0" type="box" pos="7.868 0.3435 4.35" size="0.125 0.3593 0.15" euler="0 0 0.04363" rgba="0.78 0.76 0.72 1"/>
    <geom name="cornice_1" type="box" pos="7.808 1.028 4.35" size="0.125 0.3593 0.15" euler="0 0 0.13090" rgba="0.78 0.76 0.72 1"/>
    <geom name="cornice_2" type="box" pos="7.688 1.704 4.35" size="0.125 0.3593 0.15" euler="0 0 0.21817" rgba="0.78 0.76 0.72 1"/>
    <geom name="cornice_3" type="box" pos="7.511 2.368 4.35" size="0.125 0.3593 0.15" euler="0 0 0.30543" rgba="0.78 0.76 0.72 1"/>
    <geom name="cornice_4" type="box" pos="7.276 3.014 4.35" size="0.125 0.3593 0.15" euler="0 0 0.39270" rgba="0.78 0.76 0.72 1"/>
    <geom name="cornice_5" type="box" pos="6.985 3.636 4.35" size="0.125 0.3593 0.15" euler="0 0 0.47997" rgba="0.78 0.76 0.72 1"/>
    <geom name="cornice_6" type="box" pos="6.642 4.231 4.35" size="0.125 0.3593 0.15" euler="0 0 0.56723" rgba="0.78 0.76 0.72 1"/>
    <geom name="cornice_7" type="box" pos="6.248 4.794 4.35" size="0.125 0.3593 0.15" euler="0 0 0.65450" rgba="0.78 0.76 0.72 1"/>
    <geom name="cornice_8" type="box" pos="5.806 5.32 4.35" size="0.125 0.3593 0.15" euler="0 0 0.74176" rgba="0.78 0.76 0.72 1"/>
    <geom name="cornice_9" type="box" pos="5.32 5.806 4.35" size="0.125 0.3593 0.15" euler="0 0 0.82903" rgba="0.78 0.76 0.72 1"/>
    <geom name="cornice_10" type="box" pos="4.794 6.248 4.35" size="0.125 0.3593 0.15" euler="0 0 0.91630" rgba="0.78 0.76 0.72 1"/>
    <geom name="cornice_11" type="box" pos="4.231 6.642 4.35" size="0.125 0.3593 0.15" euler="0 0 1.00356" rgba="0.78 0.76 0.72 1"/>
    <geom name="cornice_12" type="box" pos="3.636 6.985 4.35" size="0.125 0.3593 0.15" euler="0 0 1.09083" rgba="0.78 0.76 0.72 1"/>
    <geom name="cornice_13" type="box" pos="3.014 7.276 4.35" size="0.125 0.3593 0.15" euler="0 0 1.17810" rgba="0.78 0.76 0.72 1"/>
    <geom name="cornice_14" type="box" pos="2.368 7.511 4.35" size="0.125 0.3593 0.15" euler="0 0 1.26536" rgba="0.78 0.76 0.72 1"/>
    <geom name="cornice_15" type="box" pos="1.704 7.688 4.35" size="0.125 0.3593 0.15" euler="0 0 1.35263" rgba="0.78 0.76 0.72 1"/>
    <geom name="cornice_16" type="box" pos="1.028 7.808 4.35" size="0.125 0.3593 0.15" euler="0 0 1.43990" rgba="0.78 0.76 0.72 1"/>
    <geom name="cornice_17" type="box" pos="0.3435 7.868 4.35" size="0.125 0.3593 0.15" euler="0 0 1.52716" rgba="0.78 0.76 0.72 1"/>
    <geom name="cornice_18" type="box" pos="-0.3435 7.868 4.35" size="0.125 0.3593 0.15" euler="0 0 1.61443" rgba="0.78 0.76 0.72 1"/>
    <geom name="cornice_19" type="box" pos="-1.028 7.808 4.35" size="0.125 0.3593 0.15" euler="0 0 1.70170" rgba="0.78 0.76 0.72 1"/>
    <geom name="cornice_20" type="box" pos="-1.704 7.688 4.35" size="0.125 0.3593 0.15" euler="0 0 1.78896" rgba="0.78 0.76 0.72 1"/>
    <geom name="cornice_21" type="box" pos="-2.368 7.511 4.35" size="0.125 0.3593 0.15" euler="0 0 1.87623" rgba="0.78 0.76 0.72 1"/>
    <geom name="cornice_22" type="box" pos="-3.014 7.276 4.35" size="0.125 0.3593 0.15" euler="0 0 1.96350" rgba="0.78 0.76 0.72 1"/>
    <geom name="cornice_23" type="box" pos="-3.636 6.985 4.35" size="0.125 0.3593 0.15" euler="0 0 2.05076" rgba="0.78 0.76 0.72 1"/>
    <geom name="cornice_24" type="box" pos="-4.231 6.642 4.35" size="0.125 0.3593 0.15" euler="0 0 2.13803" rgba="0.78 0.76 0.72 1"/>
    <geom name="cornice_25" type="box" pos="-4.794 6.248 4.35" size="0.125 0.3593 0.15" euler="0 0 2.22529" rgba="0.78 0.76 0.72 1"/>
    <geom name="cornice_26" type="box" pos="-5.32 5.806 4.35" size="0.125 0.3593 0.15" euler="0 0 2.31256" rgba="0.78 0.76 0.72 1"/>
    <geom name="cornice_27" type="box" pos="-5.806 5.32 4.35" size="0.125 0.3593 0.15" euler="0 0 2.39983" rgba="0.78 0.76 0.72 1"/>
    <geom name="cornice_28" type="box" pos="-6.248 4.794 4.35" size="0.125 0.3593 0.15" euler="0 0 2.48709" rgba="0.78 0.76 0.72 1"/>
    <geom name="cornice_29" type="box" pos="-6.642 4.231 4.35" size="0.125 0.3593 0.15" euler="0 0 2.57436" rgba="0.78 0.76 0.72 1"/>
    <geom name="cornice_30" type="box" pos="-6.985 3.636 4.35" size="0.125 0.3593 0.15" euler="0 0 2.66163" rgba="0.78 0.76 0.72 1"/>
    <geom name="cornice_31" type="box" pos="-7.276 3.014 4.35" size="0.125 0.3593 0.15" euler="0 0 2.74889" rgba="0.78 0.76 0.72 1"/>
    <geom name="cornice_32" type="box" pos="-7.511 2.368 4.35" size="0.125 0.3593 0.15" euler="0 0 2.83616" rgba="0.78 0.76 0.72 1"/>
    <geom name="cornice_33" type="box" pos="-7.688 1.704 4.35" size="0.125 0.3593 0.15" euler="0 0 2.92343" rgba="0.78 0.76 0.72 1"/>
    <geom name="cornice_34" type="box" pos="-7.808 1.028 4.35" size="0.125 0.3593 0.15" euler="0 0 3.01069" rgba="0.78 0.76 0.72 1"/>
    <geom name="cornice_35" type="box" pos="-7.868 0.3435 4.35" size="0.125 0.3593 0.15" euler="0 0 3.09796" rgba="0.78 0.76 0.72 1"/>
    <geom name="cornice_36" type="box" pos="-7.868 -0.3435 4.35" size="0.125 0.3593 0.15" euler="0 0 3.18523" rgba="0.78 0.76 0.72 1"/>
    <geom name="cornice_37" type="box" pos="-7.808 -1.028 4.35" size="0.125 0.3593 0.15" euler="0 0 3.27249" rgba="0.78 0.76 0.72 1"/>
    <geom name="cornice_38" type="box" pos="-7.688 -1.704 4.35" size="0.125 0.3593 0.15" euler="0 0 3.35976" rgba="0.78 0.76 0.72 1"/>
    <geom name="cornice_39" type="box" pos="-7.511 -2.368 4.35" size="0.125 0.3593 0.15" euler="0 0 3.44703" rgba="0.78 0.76 0.72 1"/>
    <geom name="cornice_40" type="box" pos="-7.276 -3.014 4.35" size="0.125 0.3593 0.15" euler="0 0 3.53429" rgba="0.78 0.76 0.72 1"/>
    <geom name="cornice_41" type="box" pos="-6.985 -3.636 4.35" size="0.125 0.3593 0.15" euler="0 0 3.62156" rgba="0.78 0.76 0.72 1"/>
    <geom name="cornice_42" type="box" pos="-6.642 -4.231 4.35" size="0.125 0.3593 0.15" euler="0 0 3.70882" rgba="0.78 0.76 0.72 1"/>
    <geom name="cornice_43" type="box" pos="-6.248 -4.794 4.35" size="0.125 0.3593 0.15" euler="0 0 3.79609" rgba="0.78 0.76 0.72 1"/>
    <geom name="cornice_44" type="box" pos="-5.806 -5.32 4.35" size="0.125 0.3593 0.15" euler="0 0 3.88336" rgba="0.78 0.76 0.72 1"/>
    <geom name="cornice_45" type="box" pos="-5.32 -5.806 4.35" size="0.125 0.3593 0.15" euler="0 0 3.97062" rgba="0.78 0.76 0.72 1"/>
    <geom name="cornice_46" type="box" pos="-4.794 -6.248 4.35" size="0.125 0.3593 0.15" euler="0 0 4.05789" rgba="0.78 0.76 0.72 1"/>
    <geom name="cornice_47" type="box" pos="-4.231 -6.642 4.35" size="0.125 0.3593 0.15" euler="0 0 4.14516" rgba="0.78 0.76 0.72 1"/>
    <geom name="cornice_48" type="box" pos="-3.636 -6.985 4.35" size="0.125 0.3593 0.15" euler="0 0 4.23242" rgba="0.78 0.76 0.72 1"/>
    <geom name="cornice_49" type="box" pos="-3.014 -7.276 4.35" size="0.125 0.3593 0.15" euler="0 0 4.31969" rgba="0.78 0.76 0.72 1"/>
    <geom name="cornice_50" type="box" pos="-2.368 -7.511 4.35" size="0.125 0.3593 0.15" euler="0 0 4.40696" rgba="0.78 0.76 0.72 1"/>
    <geom name="cornice_51" type="box" pos="-1.704 -7.688 4.35" size="0.125 0.3593 0.15" euler="0 0 4.49422" rgba="0.78 0.76 0.72 1"/>
    <geom name="cornice_52" type="box" pos="-1.028 -7.808 4.35" size="0.125 0.3593 0.15" euler="0 0 4.58149" rgba="0.78 0.76 0.72 1"/>
    <geom name="cornice_53" type="box" pos="-0.3435 -7.868 4.35" size="0.125 0.3593 0.15" euler="0 0 4.66876" rgba="0.78 0.76 0.72 1"/>
    <geom name="cornice_54" type="box" pos="0.3435 -7.868 4.35" size="0.125 0.3593 0.15" euler="0 0 4.75602" rgba="0.78 0.76 0.72 1"/>
    <geom name="cornice_55" type="box" pos="1.028 -7.808 4.35" size="0.125 0.3593 0.15" euler="0 0 4.84329" rgba="0.78 0.76 0.72 1"/>
    <geom name="cornice_56" type="box" pos="1.704 -7.688 4.35" size="0.125 0.3593 0.15" euler="0 0 4.93056" rgba="0.78 0.76 0.72 1"/>
    <geom name="cornice_57" type="box" pos="2.368 -7.511 4.35" size="0.125 0.3593 0.15" euler="0 0 5.01782" rgba="0.78 0.76 0.72 1"/>
    <geom name="cornice_58" type="box" pos="3.014 -7.276 4.35" size="0.125 0.3593 0.15" euler="0 0 5.10509" rgba="0.78 0.76 0.72 1"/>
    <geom name="cornice_59" type="box" pos="3.636 -6.985 4.35" size="0.125 0.3593 0.15" euler="0 0 5.19235" rgba="0.78 0.76 0.72 1"/>
    <geom name="cornice_60" type="box" pos="4.231 -6.642 4.35" size="0.125 0.3593 0.15" euler="0 0 5.27962" rgba="0.78 0.76 0.72 1"/>
    <geom name="cornice_61" type="box" pos="4.794 -6.248 4.35" size="0.125 0.3593 0.15" euler="0 0 5.36689" rgba="0.78 0.76 0.72 1"/>
    <geom name="cornice_62" type="box" pos="5.32 -5.806 4.35" size="0.125 0.3593 0.15" euler="0 0 5.45415" rgba="0.78 0.76 0.72 1"/>
    <geom name="cornice_63" type="box" pos="5.806 -5.32 4.35" size="0.125 0.3593 0.15" euler="0 0 5.54142" rgba="0.78 0.76 0.72 1"/>
    <geom name="cornice_64" type="box" pos="6.248 -4.794 4.35" size="0.125 0.3593 0.15" euler="0 0 5.62869" rgba="0.78 0.76 0.72 1"/>
    <geom name="cornice_65" type="box" pos="6.642 -4.231 4.35" size="0.125 0.3593 0.15" euler="0 0 5.71595" rgba="0.78 0.76 0.72 1"/>
    <geom name="cornice_66" type="box" pos="6.985 -3.636 4.35" size="0.125 0.3593 0.15" euler="0 0 5.80322" rgba="0.78 0.76 0.72 1"/>
    <geom name="cornice_67" type="box" pos="7.276 -3.014 4.35" size="0.125 0.3593 0.15" euler="0 0 5.89049" rgba="0.78 0.76 0.72 1"/>
    <geom name="cornice_68" type="box" pos="7.511 -2.368 4.35" size="0.125 0.3593 0.15" euler="0 0 5.97775" rgba="0.78 0.76 0.72 1"/>
    <geom name="cornice_69" type="box" pos="7.688 -1.704 4.35" size="0.125 0.3593 0.15" euler="0 0 6.06502" rgba="0.78 0.76 0.72 1"/>
    <geom name="cornice_70" type="box" pos="7.808 -1.028 4.35" size="0.125 0.3593 0.15" euler="0 0 6.15229" rgba="0.78 0.76 0.72 1"/>
    <geom name="cornice_71" type="box" pos="7.868 -0.3435 4.35" size="0.125 0.3593 0.15" euler="0 0 6.23955" rgba="0.78 0.76 0.72 1"/>
    <!-- twelve columns (r 0.35 m) on a 5.5 m circle, and a plinth with a statue in the middle -->
    <geom name="column_0" type="cylinder" pos="5.313 1.424 3.5" size="0.35 3.5" rgba="0.78 0.76 0.72 1"/>
    <geom name="column_1" type="cylinder" pos="3.889 3.889 3.5" size="0.35 3.5" rgba="0.78 0.76 0.72 1"/>
    <geom name="column_2" type="cylinder" pos="1.424 5.313 3.5" size="0.35 3.5" rgba="0.78 0.76 0.72 1"/>
    <geom name="column_3" type="cylinder" pos="-1.424 5.313 3.5" size="0.35 3.5" rgba="0.78 0.76 0.72 1"/>
    <geom name="column_4" type="cylinder" pos="-3.889 3.889 3.5" size="0.35 3.5" rgba="0.78 0.76 0.72 1"/>
    <geom name="column_5" type="cylinder" pos="-5.313 1.424 3.5" size="0.35 3.5" rgba="0.78 0.76 0.72 1"/>
    <geom name="column_6" type="cylinder" pos="-5.313 -1.424 3.5" size="0.35 3.5" rgba="0.78 0.76 0.72 1"/>
    <geom name="column_7" type="cylinder" pos="-3.889 -3.889 3.5" size="0.35 3.5" rgba="0.78 0.76 0.72 1"/>
    <geom name="column_8" type="cylinder" pos="-1.424 -5.313 3.5" size="0.35 3.5" rgba="0.78 0.76 0.72 1"/>
    <geom name="column_9" type="cylinder" pos="1.424 -5.313 3.5" size="0.35 3.5" rgba="0.78 0.76 0.72 1"/>
    <geom name="column_10" type="cylinder" pos="3.889 -3.889 3.5" size="0.35 3.5" rgba="0.78 0.76 0.72 1"/>
    <geom name="column_11" type="cylinder" pos="5.313 -1.424 3.5" size="0.35 3.5" rgba="0.78 0.76 0.72 1"/>
    <geom name="plinth" type="box" pos="0 0 0.5" size="0.8 0.8 0.5" rgba="0.78 0.76 0.72 1"/>
    <geom name="statue_body" type="capsule" pos="0 0 1.9" size="0.3 0.6" rgba="0.70 0.68 0.64 1"/>
    <geom name="statue_head" type="sphere" pos="0 0 3" size="0.25" rgba="0.70 0.68 0.64 1"/>
    <!-- ring gallery 3.0 m wide (r 8.3 .. 11.3) under a 4.0 m ceiling; outer wall inner face r = 11.3, 0.3 m thick, -->
    <!-- opening 10 degrees (2 m) wide x 3.0 m at azimuth 270 onto the entrance hall -->
    <geom name="ceiling_gallery_0" type="box" pos="9.99 0.4362 4.05" size="1.7 0.5208 0.05" euler="0 0 0.04363" rgba="0.93 0.93 0.92 1"/>
    <geom name="ceiling_gallery_1" type="box" pos="9.914 1.305 4.05" size="1.7 0.5208 0.05" euler="0 0 0.13090" rgba="0.93 0.93 0.92 1"/>
    <geom name="ceiling_gallery_2" type="box" pos="9.763 2.164 4.05" size="1.7 0.5208 0.05" euler="0 0 0.21817" rgba="0.93 0.93 0.92 1"/>
    <geom name="ceiling_gallery_3" type="box" pos="9.537 3.007 4.05" size="1.7 0.5208 0.05" euler="0 0 0.30543" rgba="0.93 0.93 0.92 1"/>
    <geom name="ceiling_gallery_4" type="box" pos="9.239 3.827 4.05" size="1.7 0.5208 0.05" euler="0 0 0.39270" rgba="0.93 0.93 0.92 1"/>
    <geom name="ceiling_gallery_5" type="box" pos="8.87 4.617 4.05" size="1.7 0.5208 0.05" euler="0 0 0.47997" rgba="0.93 0.93 0.92 1"/>
    <geom name="ceiling_gallery_6" type="box" pos="8.434 5.373 4.05" size="1.7 0.5208 0.05" euler="0 0 0.56723" rgba="0.93 0.93 0.92 1"/>
    <geom name="ceiling_gallery_7" type="box" pos="7.934 6.088 4.05" size="1.7 0.5208 0.05" euler="0 0 0.65450" rgba="0.93 0.93 0.92 1"/>
    <geom name="ceiling_gallery_8" type="box" pos="7.373 6.756 4.05" size="1.7 0.5208 0.05" euler="0 0 0.74176" rgba="0.93 0.93 0.92 1"/>
    <geom name="ceiling_gallery_9" type="box" pos="6.756 7.373 4.05" size="1.7 0.5208 0.05" euler="0 0 0.82903" rgba="0.93 0.93 0.92 1"/>
    <geom name="ceiling_gallery_10" type="box" pos="6.088 7.934 4.05" size="1.7 0.5208 0.05" euler="0 0 0.91630" rgba="0.93 0.93 0.92 1"/>
    <geom name="ceiling_gallery_11" type="box" pos="5.373 8.434 4.05" size="1.7 0.5208 0.05" euler="0 0 1.00356" rgba="0.93 0.93 0.92 1"/>
    <geom name="ceiling_gallery_12" type="box" pos="4.617 8.87 4.05" size="1.7 0.5208 0.05" euler="0 0 1.09083" rgba="0.93 0.93 0.92 1"/>
    <geom name="ceiling_gallery_13" type="box" pos="3.827 9.239 4.05" size="1.7 0.5208 0.05" euler="0 0 1.17810" rgba="0.93 0.93 0.92 1"/>
    <geom name="ceiling_gallery_14" type="box" pos="3.007 9.537 4.05" size="1.7 0.5208 0.05" euler="0 0 1.26536" rgba="0.93 0.93 0.92 1"/>
    <geom name="ceiling_gallery_15" type="box" pos="2.164 9.763 4.05" size="1.7 0.5208 0.05" euler="0 0 1.35263" rgba="0.93 0.93 0.92 1"/>
    <geom name="ceiling_gallery_16" type="box" pos="1.305 9.914 4.05" size="1.7 0.5208 0.05" euler="0 0 1.43990" rgba="0.93 0.93 0.92 1"/>
    <geom name="ceiling_gallery_17" type="box" pos="0.4362 9.99 4.05" size="1.7 0.5208 0.05" euler="0 0 1.52716" rgba="0.93 0.93 0.92 1"/>
    <geom name="ceiling_gallery_18" type="box" pos="-0.4362 9.99 4.05" size="1.7 0.5208 0.05" euler="0 0 1.61443" rgba="0.93 0.93 0.92 1"/>
    <geom name="ceiling_gallery_19" type="box" pos="-1.305 9.914 4.05" size="1.7 0.5208 0.05" euler="0 0 1.70170" rgba="0.93 0.93 0.92 1"/>
    <geom name="ceiling_gallery_20" type="box" pos="-2.164 9.763 4.05" size="1.7 0.5208 0.05" euler="0 0 1.78896" rgba="0.93 0.93 0.92 1"/>
    <geom name="ceiling_gallery_21" type="box" pos="-3.007 9.537 4.05" size="1.7 0.5208 0.05" euler="0 0 1.87623" rgba="0.93 0.93 0.92 1"/>
    <geom name="ceiling_gallery_22" type="box" pos="-3.827 9.239 4.05" size="1.7 0.5208 0.05" euler="0 0 1.96350" rgba="0.93 0.93 0.92 1"/>
    <geom name="ceiling_gallery_23" type="box" pos="-4.617 8.87 4.05" size="1.7 0.5208 0.05" euler="0 0 2.05076" rgba="0.93 0.93 0.92 1"/>
    <geom name="ceiling_gallery_24" type="box" pos="-5.373 8.434 4.05" size="1.7 0.5208 0.05" euler="0 0 2.13803" rgba="0.93 0.93 0.92 1"/>
    <geom name="ceiling_gallery_25" type="box" pos="-6.088 7.934 4.05" size="1.7 0.5208 0.05" euler="0 0 2.22529" rgba="0.93 0.93 0.92 1"/>
    <geom name="ceiling_gallery_26" type="box" pos="-6.756 7.373 4.05" size="1.7 0.5208 0.05" euler="0 0 2.31256" rgba="0.93 0.93 0.92 1"/>
    <geom name="ceiling_gallery_27" type="box" pos="-7.373 6.756 4.05" size="1.7 0.5208 0.05" euler="0 0 2.39983" rgba="0.93 0.93 0.92 1"/>
    <geom name="ceiling_gallery_28" type="box" pos="-7.934 6.088 4.05" size="1.7 0.5208 0.05" euler="0 0 2.48709" rgba="0.93 0.93 0.92 1"/>
    <geom name="ceiling_gallery_29" type="box" pos="-8.434 5.373 4.05" size="1.7 0.5208 0.05" euler="0 0 2.57436" rgba="0.93 0.93 0.92 1"/>
    <geom name="ceiling_gallery_30" type="box" pos="-8.87 4.617 4.05" size="1.7 0.5208 0.05" euler="0 0 2.66163" rgba="0.93 0.93 0.92 1"/>
    <geom name="ceiling_gallery_31" type="box" pos="-9.239 3.827 4.05" size="1.7 0.5208 0.05" euler="0 0 2.74889" rgba="0.93 0.93 0.92 1"/>
    <geom name="ceiling_gallery_32" type="box" pos="-9.537 3.007 4.05" size="1.7 0.5208 0.05" euler="0 0 2.83616" rgba="0.93 0.93 0.92 1"/>
    <geom name="ceiling_gallery_33" type="box" pos="-9.763 2.164 4.05" size="1.7 0.5208 0.05" euler="0 0 2.92343" rgba="0.93 0.93 0.92 1"/>
    <geom name="ceiling_gallery_34" type="box" pos="-9.914 1.305 4.05" size="1.7 0.5208 0.05" euler="0 0 3.01069" rgba="0.93 0.93 0.92 1"/>
    <geom name="ceiling_gallery_35" type="box" pos="-9.99 0.4362 4.05" size="1.7 0.5208 0.05" euler="0 0 3.09796" rgba="0.93 0.93 0.92 1"/>
    <geom name="ceiling_gallery_36" type="box" pos="-9.99 -0.4362 4.05" size="1.7 0.5208 0.05" euler="0 0 3.18523" rgba="0.93 0.93 0.92 1"/>
    <geom name="ceiling_gallery_37" type="box" pos="-9.914 -1.305 4.05" size="1.7 0.5208 0.05" euler="0 0 3.27249" rgba="0.93 0.93 0.92 1"/>
    <geom name="ceiling_gallery_38" type="box" pos="-9.763 -2.164 4.05" size="1.7 0.5208 0.05" euler="0 0 3.35976" rgba="0.93 0.93 0.92 1"/>
    <geom name="ceiling_gallery_39" type="box" pos="-9.537 -3.007 4.05" size="1.7 0.5208 0.05" euler="0 0 3.44703" rgba="0.93 0.93 0.92 1"/>
    <geom name="ceiling_gallery_40" type="box" pos="-9.239 -3.827 4.05" size="1.7 0.5208 0.05" euler="0 0 3.53429" rgba="0.93 0.93 0.92 1"/>
    <geom name="ceiling_gallery_41" type="box" pos="-8.87 -4.617 4.05" size="1.7 0.5208 0.05" euler="0 0 3.62156" rgba="0.93 0.93 0.92 1"/>
    <geom name="ceiling_gallery_42" type="box" pos="-8.434 -5.373 4.05" size="1.7 0.5208 0.05" euler="0 0 3.70882" rgba="0.93 0.93 0.92 1"/>
    <geom name="ceiling_gallery_43" type="box" pos="-7.934 -6.088 4.05" size="1.7 0.5208 0.05" euler="0 0 3.79609" rgba="0.93 0.93 0.92 1"/>
    <geom name="ceiling_gallery_44" type="box" pos="-7.373 -6.756 4.05" size="1.7 0.5208 0.05" euler="0 0 3.88336" rgba="0.93 0.93 0.92 1"/>
    <geom name="ceiling_gallery_45" type="box" pos="-6.756 -7.373 4.05" size="1.7 0.5208 0.05" euler="0 0 3.97062" rgba="0.93 0.93 0.92 1"/>
    <geom name="ceiling_gallery_46" type="box" pos="-6.088 -7.934 4.05" size="1.7 0.5208 0.05" euler="0 0 4.05789" rgba="0.93 0.93 0.92 1"/>
    <geom name="ceiling_gallery_47" type="box" pos="-5.373 -8.434 4.05" size="1.7 0.5208 0.05" euler="0 0 4.14516" rgba="0.93 0.93 0.92 1"/>
    <geom name="ceiling_gallery_48" type="box" pos="-4.617 -8.87 4.05" size="1.7 0.5208 0.05" euler="0 0 4.23242" rgba="0.93 0.93 0.92 1"/>
    <geom name="ceiling_gallery_49" type="box" pos="-3.827 -9.239 4.05" size="1.7 0.5208 0.05" euler="0 0 4.31969" rgba="0.93 0.93 0.92 1"/>
    <geom name="ceiling_gallery_50" type="box" pos="-3.007 -9.537 4.05" size="1.7 0.5208 0.05" euler="0 0 4.40696" rgba="0.93 0.93 0.92 1"/>
    <geom name="ceiling_gallery_51" type="box" pos="-2.164 -9.763 4.05" size="1.7 0.5208 0.05" euler="0 0 4.49422" rgba="0.93 0.93 0.92 1"/>
    <geom name="ceiling_gallery_52" type="box" pos="-1.305 -9.914 4.05" size="1.7 0.5208 0.05" euler="0 0 4.58149" rgba="0.93 0.93 0.92 1"/>
    <geom name="ceiling_gallery_53" type="box" pos="-0.4362 -9.99 4.05" size="1.7 0.5208 0.05" euler="0 0 4.66876" rgba="0.93 0.93 0.92 1"/>
    <geom name="ceiling_gallery_54" type="box" pos="0.4362 -9.99 4.05" size="1.7 0.5208 0.05" euler="0 0 4.75602" rgba="0.93 0.93 0.92 1"/>
    <geom name="ceiling_gallery_55" type="box" pos="1.305 -9.914 4.05" size="1.7 0.5208 0.05" euler="0 0 4.84329" rgba="0.93 0.93 0.92 1"/>
    <geom name="ceiling_gallery_56" type="box" pos="2.164 -9.763 4.05" size="1.7 0.5208 0.05" euler="0 0 4.93056" rgba="0.93 0.93 0.92 1"/>
    <geom name="ceiling_gallery_57" type="box" pos="3.007 -9.537 4.05" size="1.7 0.5208 0.05" euler="0 0 5.01782" rgba="0.93 0.93 0.92 1"/>
    <geom name="ceiling_gallery_58" type="box" pos="3.827 -9.239 4.05" size="1.7 0.5208 0.05" euler="0 0 5.10509" rgba="0.93 0.93 0.92 1"/>
    <geom name="ceiling_gallery_59" type="box" pos="4.617 -8.87 4.05" size="1.7 0.5208 0.05" euler="0 0 5.19235" rgba="0.93 0.93 0.92 1"/>
    <geom name="ceiling_gallery_60" type="box" pos="5.373 -8.434 4.05" size="1.7 0.5208 0.05" euler="0 0 5.27962" rgba="0.93 0.93 0.92 1"/>
    <geom name="ceiling_gallery_61" type="box" pos="6.088 -7.934 4.05" size="1.7 0.5208 0.05" euler="0 0 5.36689" rgba="0.93 0.93 0.92 1"/>
    <geom name="ceiling_gallery_62" type="box" pos="6.756 -7.373 4.05" size="1.7 0.5208 0.05" euler="0 0 5.45415" rgba="0.93 0.93 0.92 1"/>
    <geom name="ceiling_gallery_63" type="box" pos="7.373 -6.756 4.05" size="1.7 0.5208 0.05" euler="0 0 5.54142" rgba="0.93 0.93 0.92 1"/>
    <geom name="ceiling_gallery_64" type="box" pos="7.934 -6.088 4.05" size="1.7 0.5208 0.05" euler="0 0 5.62869" rgba="0.93 0.93 0.92 1"/>
    <geom name="ceiling_gallery_65" type="box" pos="8.434 -5.373 4.05" size="1.7 0.5208 0.05" euler="0 0 5.71595" rgba="0.93 0.93 0.92 1"/>
    <geom name="ceiling_gallery_66" type="box" pos="8.87 -4.617 4.05" size="1.7 0.5208 0.05" euler="0 0 5.80322" rgba="0.93 0.93 0.92 1"/>
    <geom name="ceiling_gallery_67" type="box" pos="9.239 -3.827 4.05" size="1.7 0.5208 0.05" euler="0 0 5.89049" rgba="0.93 0.93 0.92 1"/>
    <geom name="ceiling_gallery_68" type="box" pos="9.537 -3.007 4.05" size="1.7 0.5208 0.05" euler="0 0 5.97775" rgba="0.93 0.93 0.92 1"/>
    <geom name="ceiling_gallery_69" type="box" pos="9.763 -2.164 4.05" size="1.7 0.5208 0.05" euler="0 0 6.06502" rgba="0.93 0.93 0.92 1"/>
    <geom name="ceiling_gallery_70" type="box" pos="9.914 -1.305 4.05" size="1.7 0.5208 0.05" euler="0 0 6.15229" rgba="0.93 0.93 0.92 1"/>
    <geom name="ceiling_gallery_71" type="box" pos="9.99 -0.4362 4.05" size="1.7 0.5208 0.05" euler="0 0 6.23955" rgba="0.93 0.93 0.92 1"/>
    <geom name="wall_outer_seg0" type="box" pos="11.44 0.4994 2" size="0.15 0.5165 2" euler="0 0 0.04363" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_outer_seg1" type="box" pos="11.35 1.495 2" size="0.15 0.5165 2" euler="0 0 0.13090" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_outer_seg2" type="box" pos="11.18 2.478 2" size="0.15 0.5165 2" euler="0 0 0.21817" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_outer_seg3" type="box" pos="10.92 3.443 2" size="0.15 0.5165 2" euler="0 0 0.30543" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_outer_seg4" type="box" pos="10.58 4.382 2" size="0.15 0.5165 2" euler="0 0 0.39270" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_outer_seg5" type="box" pos="10.16 5.287 2" size="0.15 0.5165 2" euler="0 0 0.47997" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_outer_seg6" type="box" pos="9.657 6.152 2" size="0.15 0.5165 2" euler="0 0 0.56723" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_outer_seg7" type="box" pos="9.084 6.97 2" size="0.15 0.5165 2" euler="0 0 0.65450" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_outer_seg8" type="box" pos="8.442 7.736 2" size="0.15 0.5165 2" euler="0 0 0.74176" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_outer_seg9" type="box" pos="7.736 8.442 2" size="0.15 0.5165 2" euler="0 0 0.82903" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_outer_seg10" type="box" pos="6.97 9.084 2" size="0.15 0.5165 2" euler="0 0 0.91630" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_outer_seg11" type="box" pos="6.152 9.657 2" size="0.15 0.5165 2" euler="0 0 1.00356" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_outer_seg12" type="box" pos="5.287 10.16 2" size="0.15 0.5165 2" euler="0 0 1.09083" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_outer_seg13" type="box" pos="4.382 10.58 2" size="0.15 0.5165 2" euler="0 0 1.17810" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_outer_seg14" type="box" pos="3.443 10.92 2" size="0.15 0.5165 2" euler="0 0 1.26536" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_outer_seg15" type="box" pos="2.478 11.18 2" size="0.15 0.5165 2" euler="0 0 1.35263" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_outer_seg16" type="box" pos="1.495 11.35 2" size="0.15 0.5165 2" euler="0 0 1.43990" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_outer_seg17" type="box" pos="0.4994 11.44 2" size="0.15 0.5165 2" euler="0 0 1.52716" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_outer_seg18" type="box" pos="-0.4994 11.44 2" size="0.15 0.5165 2" euler="0 0 1.61443" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_outer_seg19" type="box" pos="-1.495 11.35 2" size="0.15 0.5165 2" euler="0 0 1.70170" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_outer_seg20" type="box" pos="-2.478 11.18 2" size="0.15 0.5165 2" euler="0 0 1.78896" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_outer_seg21" type="box" pos="-3.443 10.92 2" size="0.15 0.5165 2" euler="0 0 1.87623" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_outer_seg22" type="box" pos="-4.382 10.58 2" size="0.15 0.5165 2" euler="0 0 1.96350" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_outer_seg23" type="box" pos="-5.287 10.16 2" size="0.15 0.5165 2" euler="0 0 2.05076" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_outer_seg24" type="box" pos="-6.152 9.657 2" size="0.15 0.5165 2" euler="0 0 2.13803" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_outer_seg25" type="box" pos="-6.97 9.084 2" size="0.15 0.5165 2" euler="0 0 2.22529" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_outer_seg26" type="box" pos="-7.736 8.442 2" size="0.15 0.5165 2" euler="0 0 2.31256" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_outer_seg27" type="box" pos="-8.442 7.736 2" size="0.15 0.5165 2" euler="0 0 2.39983" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_outer_seg28" type="box" pos="-9.084 6.97 2" size="0.15 0.5165 2" euler="0 0 2.48709" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_outer_seg29" type="box" pos="-9.657 6.152 2" size="0.15 0.5165 2" euler="0 0 2.57436" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_outer_seg30" type="box" pos="-10.16 5.287 2" size="0.15 0.5165 2" euler="0 0 2.66163" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_outer_seg31" type="box" pos="-10.58 4.382 2" size="0.15 0.5165 2" euler="0 0 2.74889" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_outer_seg32" type="box" pos="-10.92 3.443 2" size="0.15 0.5165 2" euler="0 0 2.83616" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_outer_seg33" type="box" pos="-11.18 2.478 2" size="0.15 0.5165 2" euler="0 0 2.92343" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_outer_seg34" type="box" pos="-11.35 1.495 2" size="0.15 0.5165 2" euler="0 0 3.01069" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_outer_seg35" type="box" pos="-11.44 0.4994 2" size="0.15 0.5165 2" euler="0 0 3.09796" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_outer_seg36" type="box" pos="-11.44 -0.4994 2" size="0.15 0.5165 2" euler="0 0 3.18523" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_outer_seg37" type="box" pos="-11.35 -1.495 2" size="0.15 0.5165 2" euler="0 0 3.27249" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_outer_seg38" type="box" pos="-11.18 -2.478 2" size="0.15 0.5165 2" euler="0 0 3.35976" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_outer_seg39" type="box" pos="-10.92 -3.443 2" size="0.15 0.5165 2" euler="0 0 3.44703" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_outer_seg40" type="box" pos="-10.58 -4.382 2" size="0.15 0.5165 2" euler="0 0 3.53429" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_outer_seg41" type="box" pos="-10.16 -5.287 2" size="0.15 0.5165 2" euler="0 0 3.62156" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_outer_seg42" type="box" pos="-9.657 -6.152 2" size="0.15 0.5165 2" euler="0 0 3.70882" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_outer_seg43" type="box" pos="-9.084 -6.97 2" size="0.15 0.5165 2" euler="0 0 3.79609" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_outer_seg44" type="box" pos="-8.442 -7.736 2" size="0.15 0.5165 2" euler="0 0 3.88336" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_outer_seg45" type="box" pos="-7.736 -8.442 2" size="0.15 0.5165 2" euler="0 0 3.97062" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_outer_seg46" type="box" pos="-6.97 -9.084 2" size="0.15 0.5165 2" euler="0 0 4.05789" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_outer_seg47" type="box" pos="-6.152 -9.657 2" size="0.15 0.5165 2" euler="0 0 4.14516" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_outer_seg48" type="box" pos="-5.287 -10.16 2" size="0.15 0.5165 2" euler="0 0 4.23242" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_outer_seg49" type="box" pos="-4.382 -10.58 2" size="0.15 0.5165 2" euler="0 0 4.31969" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_outer_seg50" type="box" pos="-3.443 -10.92 2" size="0.15 0.5165 2" euler="0 0 4.40696" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_outer_seg51" type="box" pos="-2.478 -11.18 2" size="0.15 0.5165 2" euler="0 0 4.49422" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_outer_seg52" type="box" pos="-1.495 -11.35 2" size="0.15 0.5165 2" euler="0 0 4.58149" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_outer_lintel53" type="box" pos="-0.4994 -11.44 3.5" size="0.15 0.5165 0.5" euler="0 0 4.66876" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_outer_lintel54" type="box" pos="0.4994 -11.44 3.5" size="0.15 0.5165 0.5" euler="0 0 4.75602" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_outer_seg55" type="box" pos="1.495 -11.35 2" size="0.15 0.5165 2" euler="0 0 4.84329" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_outer_seg56" type="box" pos="2.478 -11.18 2" size="0.15 0.5165 2" euler="0 0 4.93056" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_outer_seg57" type="box" pos="3.443 -10.92 2" size="0.15 0.5165 2" euler="0 0 5.01782" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_outer_seg58" type="box" pos="4.382 -10.58 2" size="0.15 0.5165 2" euler="0 0 5.10509" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_outer_seg59" type="box" pos="5.287 -10.16 2" size="0.15 0.5165 2" euler="0 0 5.19235" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_outer_seg60" type="box" pos="6.152 -9.657 2" size="0.15 0.5165 2" euler="0 0 5.27962" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_outer_seg61" type="box" pos="6.97 -9.084 2" size="0.15 0.5165 2" euler="0 0 5.36689" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_outer_seg62" type="box" pos="7.736 -8.442 2" size="0.15 0.5165 2" euler="0 0 5.45415" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_outer_seg63" type="box" pos="8.442 -7.736 2" size="0.15 0.5165 2" euler="0 0 5.54142" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_outer_seg64" type="box" pos="9.084 -6.97 2" size="0.15 0.5165 2" euler="0 0 5.62869" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_outer_seg65" type="box" pos="9.657 -6.152 2" size="0.15 0.5165 2" euler="0 0 5.71595" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_outer_seg66" type="box" pos="10.16 -5.287 2" size="0.15 0.5165 2" euler="0 0 5.80322" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_outer_seg67" type="box" pos="10.58 -4.382 2" size="0.15 0.5165 2" euler="0 0 5.89049" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_outer_seg68" type="box" pos="10.92 -3.443 2" size="0.15 0.5165 2" euler="0 0 5.97775" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_outer_seg69" type="box" pos="11.18 -2.478 2" size="0.15 0.5165 2" euler="0 0 6.06502" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_outer_seg70" type="box" pos="11.35 -1.495 2" size="0.15 0.5165 2" euler="0 0 6.15229" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_outer_seg71" type="box" pos="11.44 -0.4994 2" size="0.15 0.5165 2" euler="0 0 6.23955" rgba="0.86 0.82 0.74 1"/>
    <!-- paintings (2-4 cm proud) on the outer wall every 15 degrees from 150 to 390 degrees (none over the opening); display cases -->
    <!-- and benches; the arc from 30 to 130 degrees (about 17 m) is plain -->
    <geom name="painting_0" type="box" pos="-9.769 5.64 1.6" size="0.02 0.5 0.4" euler="0 0 2.61799" rgba="0.45 0.30 0.20 1"/>
    <geom name="painting_1" type="box" pos="-10.9 2.919 1.7" size="0.03 0.8 0.6" euler="0 0 2.87979" rgba="0.45 0.30 0.20 1"/>
    <geom name="painting_2" type="box" pos="-11.28 1.381e-15 1.6" size="0.02 1.1 0.4" euler="0 0 3.14159" rgba="0.45 0.30 0.20 1"/>
    <geom name="painting_3" type="box" pos="-10.9 -2.919 1.7" size="0.03 0.5 0.6" euler="0 0 3.40339" rgba="0.45 0.30 0.20 1"/>
    <geom name="painting_4" type="box" pos="-9.769 -5.64 1.6" size="0.02 0.8 0.4" euler="0 0 3.66519" rgba="0.45 0.30 0.20 1"/>
    <geom name="painting_5" type="box" pos="-7.976 -7.976 1.7" size="0.03 1.1 0.6" euler="0 0 3.92699" rgba="0.45 0.30 0.20 1"/>
    <geom name="painting_6" type="box" pos="-5.64 -9.769 1.6" size="0.02 0.5 0.4" euler="0 0 4.18879" rgba="0.45 0.30 0.20 1"/>
    <geom name="painting_7" type="box" pos="-2.919 -10.9 1.7" size="0.03 0.8 0.6" euler="0 0 4.45059" rgba="0.45 0.30 0.20 1"/>
    <geom name="painting_8" type="box" pos="2.919 -10.9 1.6" size="0.02 1.1 0.4" euler="0 0 4.97419" rgba="0.45 0.30 0.20 1"/>
    <geom name="painting_9" type="box" pos="5.64 -9.769 1.7" size="0.03 0.5 0.6" euler="0 0 5.23599" rgba="0.45 0.30 0.20 1"/>
    <geom name="painting_10" type="box" pos="7.976 -7.976 1.6" size="0.02 0.8 0.4" euler="0 0 5.49779" rgba="0.45 0.30 0.20 1"/>
    <geom name="painting_11" type="box" pos="9.769 -5.64 1.7" size="0.03 1.1 0.6" euler="0 0 5.75959" rgba="0.45 0.30 0.20 1"/>
    <geom name="painting_12" type="box" pos="10.9 -2.919 1.6" size="0.02 0.5 0.4" euler="0 0 6.02139" rgba="0.45 0.30 0.20 1"/>
    <geom name="painting_13" type="box" pos="11.28 -2.763e-15 1.7" size="0.03 0.8 0.6" euler="0 0 6.28319" rgba="0.45 0.30 0.20 1"/>
    <geom name="painting_14" type="box" pos="10.9 2.919 1.6" size="0.02 1.1 0.4" euler="0 0 6.54498" rgba="0.45 0.30 0.20 1"/>
    <geom name="painting_15" type="box" pos="9.769 5.64 1.7" size="0.03 0.5 0.6" euler="0 0 6.80678" rgba="0.45 0.30 0.20 1"/>
    <geom name="display_case_0" type="box" pos="-10.86 1.429 0.5" size="0.3 0.6 0.5" euler="0 0 3.01069" rgba="0.40 0.42 0.45 1"/>
    <geom name="display_glass_0" type="box" pos="-10.86 1.429 1.3" size="0.28 0.58 0.3" euler="0 0 3.01069" rgba="0.75 0.85 0.90 1"/>
    <geom name="display_case_1" type="box" pos="-10.12 -4.19 0.5" size="0.3 0.6 0.5" euler="0 0 3.53429" rgba="0.40 0.42 0.45 1"/>
    <geom name="display_glass_1" type="box" pos="-10.12 -4.19 1.3" size="0.28 0.58 0.3" euler="0 0 3.53429" rgba="0.75 0.85 0.90 1"/>
    <geom name="display_case_2" type="box" pos="-6.666 -8.687 0.5" size="0.3 0.6 0.5" euler="0 0 4.05789" rgba="0.40 0.42 0.45 1"/>
    <geom name="display_glass_2" type="box" pos="-6.666 -8.687 1.3" size="0.28 0.58 0.3" euler="0 0 4.05789" rgba="0.75 0.85 0.90 1"/>
    <geom name="display_case_3" type="box" pos="8.687 -6.666 0.5" size="0.3 0.6 0.5" euler="0 0 5.62869" rgba="0.40 0.42 0.45 1"/>
    <geom name="display_glass_3" type="box" pos="8.687 -6.666 1.3" size="0.28 0.58 0.3" euler="0 0 5.62869" rgba="0.75 0.85 0.90 1"/>
    <geom name="display_case_4" type="box" pos="10.86 -1.429 0.5" size="0.3 0.6 0.5" euler="0 0 6.15229" rgba="0.40 0.42 0.45 1"/>
    <geom name="display_glass_4" type="box" pos="10.86 -1.429 1.3" size="0.28 0.58 0.3" euler="0 0 6.15229" rgba="0.75 0.85 0.90 1"/>
    <geom name="bench_0" type="box" pos="-7.945 3.291 0.225" size="0.2 0.8 0.225" euler="0 0 2.74889" rgba="0.50 0.36 0.24 1"/>
    <geom name="bench_1" type="box" pos="-6.823 -5.235 0.225" size="0.2 0.8 0.225" euler="0 0 3.79609" rgba="0.50 0.36 0.24 1"/>
    <geom name="bench_2" type="box" pos="3.291 -7.945 0.225" size="0.2 0.8 0.225" euler="0 0 5.10509" rgba="0.50 0.36 0.24 1"/>
    <geom name="bench_3" type="box" pos="7.945 -3.291 0.225" size="0.2 0.8 0.225" euler="0 0 5.89049" rgba="0.50 0.36 0.24 1"/>
    <!-- entrance hall south of the gallery: x -5 .. 5, y -19 .. the outer wall; ceiling z = 4.0 -->
    <geom name="ceiling_hall" type="box" pos="0 -15.5 4.05" size="5.3 4.6 0.05" rgba="0.93 0.93 0.92 1"/>
    <geom name="wall_hall_south" type="box" pos="0 -19.15 2" size="5.3 0.15 2" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_hall_west" type="box" pos="-5.15 -14.75 2" size="0.15 4.55 2" rgba="0.86 0.82 0.74 1"/>
    <geom name="wall_hall_east" type="box" pos="5.15 -14.75 2" size="0.15 4.55 2" rgba="0.86 0.82 0.74 1"/>
    <geom name="reception_desk" type="box" pos="3.2 -17 0.55" size="1.2 0.4 0.55" rgba="0.45 0.35 0.28 1"/>
    <geom name="reception_return" type="box" pos="2.4 -16.2 0.55" size="0.4 0.4 0.55" rgba="0.45 0.35 0.28 1"/>
    <geom name="coat_stand" type="cylinder" pos="-4.4 -18.3 0.9" size="0.05 0.9" rgba="0.30 0.30 0.30 1"/>
    <geom name="hall_bench_0" type="box" pos="-3.5 -18.5 0.225" size="0.7 0.2 0.225" rgba="0.50 0.36 0.24 1"/>
    <geom name="hall_bench_1" type="box" pos="-1.5 -18.5 0.225" size="0.7 0.2 0.225" rgba="0.50 0.36 0.24 1"/>
    <geom name="barrier_post_w0" type="cylinder" pos="-1.2 -13 0.5" size="0.04 0.5" rgba="0.30 0.30 0.30 1"/>
    <geom name="barrier_post_e0" type="cylinder" pos="1.2 -13 0.5" size="0.04 0.5" rgba="0.30 0.30 0.30 1"/>
    <geom name="barrier_post_w1" type="cylinder" pos="-1.2 -15 0.5" size="0.04 0.5" rgba="0.30 0.30 0.30 1"/>
    <geom name="barrier_post_e1" type="cylinder" pos="1.2 -15 0.5" size="0.04 0.5" rgba="0.30 0.30 0.30 1"/>
    <geom name="poster_board" type="box" pos="-4.97 -15 1.5" size="0.03 0.8 0.6" rgba="0.30 0.40 0.55 1"/>
  </worldbody>
</mujoco>
