<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-16T08:40:36.701394+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <osm-files value="/work/wt-osm/networks/city/city.osm"/>
    </input>

    <output>
        <output-file value="city.net.xml"/>
        <output.street-names value="true"/>
    </output>

    <projection>
        <proj.utm value="true"/>
    </projection>

    <processing>
        <geometry.remove value="true"/>
        <roundabouts.guess value="true"/>
    </processing>

    <tls_building>
        <tls.discard-simple value="true"/>
        <tls.join value="true"/>
        <tls.guess-signals value="true"/>
    </tls_building>

    <ramp_guessing>
        <ramps.guess value="true"/>
    </ramp_guessing>

    <edge_removal>
        <keep-edges.by-vclass value="passenger"/>
        <remove-edges.isolated value="true"/>
    </edge_removal>

    <junctions>
        <no-turnarounds.except-deadend value="true"/>
        <junctions.join value="true"/>
    </junctions>

</netconvertConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="-691513.87,-5334712.40" convBoundary="0.00,0.00,1123.47,1061.08" origBoundary="11.574675,48.136707,11.589526,48.146132" projParameter="+proj=utm +zone=32 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>

    <type id="highway.residential" priority="3" numLanes="1" speed="13.89" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" oneway="0"/>
    <type id="highway.secondary" priority="11" numLanes="1" speed="27.78" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" oneway="0"/>
    <type id="highway.tertiary" priority="10" numLanes="1" speed="22.22" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" oneway="0"/>

    <edge id=":1_0" function="internal">
        <lane id=":1_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.09" length="7.39" shape="52.40,54.97 52.20,52.97 52.67,51.35 53.81,50.11 55.63,49.25"/>
    </edge>
    <edge id=":1_1" function="internal">
        <lane id=":1_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.91" length="2.46" shape="56.58,52.30 55.98,52.59 55.60,53.00 55.44,53.54 55.51,54.21"/>
    </edge>
    <edge id=":100_0" function="internal">
        <lane id=":100_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.58" length="9.36" shape="417.57,388.14 415.28,386.41 413.49,386.18 412.19,387.44 411.39,390.20"/>
    </edge>
    <edge id=":100_1" function="internal">
        <lane id=":100_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="24.28" shape="417.57,388.14 411.30,382.46 405.85,378.45 401.22,376.11 397.42,375.44"/>
    </edge>
    <edge id=":100_2" function="internal">
        <lane id=":100_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="28.78" shape="417.57,388.14 412.44,382.65 408.01,376.65 404.60,370.11 402.53,363.01"/>
        <lane id=":100_2_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="28.78" shape="419.81,385.85 414.82,380.63 410.70,375.23 407.61,369.28 405.68,362.46"/>
    </edge>
    <edge id=":100_4" function="internal">
        <lane id=":100_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="23.94" shape="411.98,361.35 413.62,367.64 416.09,372.39 419.58,376.60 424.28,381.27"/>
    </edge>
    <edge id=":100_5" function="internal">
        <lane id=":100_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="28.46" shape="411.98,361.35 412.83,368.63 412.91,375.76 412.38,382.91 411.39,390.20"/>
        <lane id=":100_5_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="28.46" shape="408.83,361.90 409.68,369.01 409.76,375.79 409.22,382.57 408.23,389.70"/>
    </edge>
    <edge id=":100_7" function="internal">
        <lane id=":100_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="20.81" shape="408.83,361.90 408.96,367.57 407.10,371.72 403.25,374.34 397.42,375.44"/>
    </edge>
    <edge id=":100_8" function="internal">
        <lane id=":100_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.40" length="9.53" shape="397.11,369.05 399.85,368.55 401.67,367.38 402.56,365.53 402.53,363.01"/>
    </edge>
    <edge id=":100_9" function="internal">
        <lane id=":100_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="30.63" shape="397.11,369.05 404.03,369.55 410.87,371.76 417.62,375.66 424.28,381.27"/>
        <lane id=":100_9_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="28.00" shape="397.26,372.24 403.52,372.72 409.73,374.76 415.91,378.38 422.04,383.56"/>
    </edge>
    <edge id=":100_11" function="internal">
        <lane id=":100_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="24.57" shape="397.26,372.24 403.13,373.08 406.91,376.27 408.61,381.81 408.23,389.70"/>
    </edge>
    <edge id=":100_12" function="internal">
        <lane id=":100_12_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.12" length="12.75" shape="401.91,388.71 402.25,384.19 401.64,381.01 400.08,379.15 397.58,378.63"/>
    </edge>
    <edge id=":100_13" function="internal">
        <lane id=":100_13_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="26.37" shape="401.91,388.71 402.90,381.91 403.44,375.85 403.37,369.79 402.53,363.01"/>
        <lane id=":100_13_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="26.37" shape="405.07,389.20 406.06,382.24 406.60,375.82 406.53,369.40 405.68,362.46"/>
    </edge>
    <edge id=":100_15" function="internal">
        <lane id=":100_15_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="25.70" shape="405.07,389.20 407.26,381.63 410.82,378.17 415.75,378.81 422.04,383.56"/>
    </edge>
    <edge id=":102_0" function="internal">
        <lane id=":102_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.56" length="11.15" shape="388.83,519.15 388.07,515.59 386.91,514.33 385.34,515.39 383.37,518.76"/>
    </edge>
    <edge id=":102_1" function="internal">
        <lane id=":102_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="27.56" shape="388.83,519.15 388.39,514.15 388.11,507.25 388.23,499.43 388.99,491.66"/>
    </edge>
    <edge id=":102_2" function="internal">
        <lane id=":102_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="27.37" shape="388.83,519.15 388.86,511.72 390.83,505.48 394.73,500.43 400.58,496.57"/>
    </edge>
    <edge id=":102_3" function="internal">
        <lane id=":102_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="23.37" shape="401.96,499.45 397.00,502.74 393.69,507.06 392.02,512.41 392.01,518.78"/>
    </edge>
    <edge id=":102_4" function="internal">
        <lane id=":102_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="26.97" shape="401.96,499.45 397.46,502.75 391.79,508.23 386.55,514.15 383.37,518.76"/>
    </edge>
    <edge id=":102_5" function="internal">
        <lane id=":102_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.13" length="21.47" shape="401.96,499.45 395.40,501.72 391.05,501.18 388.91,497.83 388.99,491.66"/>
    </edge>
    <edge id=":102_6" function="internal">
        <lane id=":102_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.59" length="9.34" shape="395.32,492.65 395.24,495.51 396.09,497.11 397.87,497.46 400.58,496.57"/>
    </edge>
    <edge id=":102_7" function="internal">
        <lane id=":102_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="26.38" shape="395.32,492.65 394.06,500.21 392.86,507.56 392.06,513.99 392.01,518.78"/>
    </edge>
    <edge id=":102_8" function="internal">
        <lane id=":102_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="28.09" shape="392.16,492.16 390.43,499.85 387.99,507.47 385.44,514.09 383.37,518.76"/>
    </edge>
    <edge id=":102_9" function="internal">
        <lane id=":102_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="26.80" shape="380.48,517.37 382.02,512.77 383.39,506.28 384.65,498.79 385.83,491.16"/>
    </edge>
    <edge id=":102_10" function="internal">
        <lane id=":102_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="29.08" shape="380.48,517.37 383.90,512.52 389.65,506.09 395.84,500.10 400.58,496.57"/>
    </edge>
    <edge id=":102_11" function="internal">
        <lane id=":102_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.46" length="15.72" shape="380.48,517.37 383.36,514.24 387.01,513.50 390.28,515.04 392.01,518.78"/>
    </edge>
    <edge id=":105_0" function="internal">
        <lane id=":105_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.61" length="10.01" shape="404.34,591.81 402.03,589.92 400.27,589.74 399.07,591.27 398.42,594.51"/>
    </edge>
    <edge id=":105_1" function="internal">
        <lane id=":105_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="17.07" shape="404.34,591.81 400.76,588.69 397.01,586.73 393.10,585.95 389.02,586.33"/>
    </edge>
    <edge id=":105_2" function="internal">
        <lane id=":105_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="21.31" shape="404.34,591.81 401.54,588.01 398.66,582.81 396.32,577.36 395.12,572.80"/>
    </edge>
    <edge id=":105_3" function="internal">
        <lane id=":105_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="19.31" shape="398.30,572.43 399.37,576.70 401.41,581.52 404.00,586.10 406.67,589.62"/>
    </edge>
    <edge id=":105_4" function="internal">
        <lane id=":105_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="22.10" shape="398.30,572.43 398.62,577.28 398.75,583.47 398.67,589.66 398.42,594.51"/>
    </edge>
    <edge id=":105_5" function="internal">
        <lane id=":105_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="18.62" shape="398.30,572.43 398.22,577.59 396.65,581.62 393.58,584.54 389.02,586.33"/>
    </edge>
    <edge id=":105_6" function="internal">
        <lane id=":105_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.59" length="11.58" shape="387.57,580.10 391.11,578.93 393.55,577.32 394.88,575.28 395.12,572.80"/>
    </edge>
    <edge id=":105_7" function="internal">
        <lane id=":105_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="22.24" shape="387.57,580.10 391.87,579.97 396.49,581.51 401.43,584.73 406.67,589.62"/>
    </edge>
    <edge id=":105_8" function="internal">
        <lane id=":105_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.26" length="18.86" shape="388.29,583.22 393.19,582.93 396.51,584.72 398.26,588.58 398.42,594.51"/>
    </edge>
    <edge id=":105_9" function="internal">
        <lane id=":105_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.93" length="9.10" shape="395.24,594.23 395.10,591.61 394.14,589.94 392.35,589.22 389.74,589.45"/>
    </edge>
    <edge id=":105_10" function="internal">
        <lane id=":105_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="21.45" shape="395.24,594.23 395.49,589.48 395.56,583.51 395.44,577.55 395.12,572.80"/>
    </edge>
    <edge id=":105_11" function="internal">
        <lane id=":105_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.47" length="19.02" shape="395.24,594.23 396.46,588.21 398.78,585.43 402.18,585.90 406.67,589.62"/>
    </edge>
    <edge id=":107_0" function="internal">
        <lane id=":107_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="19.35" shape="389.87,696.00 387.89,692.05 385.20,687.55 382.31,683.16 379.73,679.55"/>
    </edge>
    <edge id=":107_1" function="internal">
        <lane id=":107_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="20.18" shape="389.87,696.00 388.68,691.64 388.00,686.16 387.77,680.60 387.92,676.03"/>
    </edge>
    <edge id=":107_2" function="internal">
        <lane id=":107_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.10" length="4.95" shape="389.87,696.00 388.92,692.07 389.13,691.18"/>
    </edge>
    <edge id=":107_12" function="internal">
        <lane id=":107_12_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.10" length="10.64" shape="389.13,691.18 389.68,688.80 392.15,686.20 396.33,684.26"/>
    </edge>
    <edge id=":107_3" function="internal">
        <lane id=":107_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.63" length="10.09" shape="397.30,687.31 394.50,688.58 392.82,690.24 392.26,692.30 392.82,694.75"/>
    </edge>
    <edge id=":107_4" function="internal">
        <lane id=":107_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="20.57" shape="397.30,687.31 392.65,687.96 388.17,686.88 383.87,684.08 379.73,679.55"/>
    </edge>
    <edge id=":107_5" function="internal">
        <lane id=":107_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.03" length="18.63" shape="397.30,687.31 392.71,687.88 389.61,686.19 388.02,682.24 387.92,676.03"/>
    </edge>
    <edge id=":107_6" function="internal">
        <lane id=":107_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.52" length="11.83" shape="391.11,676.32 391.11,680.52 391.98,683.25 393.72,684.49 396.33,684.26"/>
    </edge>
    <edge id=":107_7" function="internal">
        <lane id=":107_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="18.64" shape="391.11,676.32 390.92,680.65 391.07,685.67 391.67,690.63 392.82,694.75"/>
    </edge>
    <edge id=":107_8" function="internal">
        <lane id=":107_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.47" length="4.40" shape="391.11,676.32 390.26,680.63"/>
    </edge>
    <edge id=":107_13" function="internal">
        <lane id=":107_13_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.47" length="15.64" shape="390.26,680.63 389.85,682.68 387.53,685.34 384.16,684.30 379.73,679.55"/>
    </edge>
    <edge id=":107_9" function="internal">
        <lane id=":107_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.46" length="9.92" shape="382.29,677.63 384.48,679.98 386.15,680.50 387.30,679.18 387.92,676.03"/>
    </edge>
    <edge id=":107_10" function="internal">
        <lane id=":107_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="16.60" shape="382.29,677.63 385.69,681.41 389.17,683.77 392.71,684.72 396.33,684.26"/>
    </edge>
    <edge id=":107_11" function="internal">
        <lane id=":107_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="20.12" shape="382.29,677.63 384.93,681.35 387.95,685.97 390.78,690.70 392.82,694.75"/>
    </edge>
    <edge id=":11_0" function="internal">
        <lane id=":11_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="20.03" shape="136.29,350.65 129.08,350.63 123.49,351.26 119.52,352.54 117.18,354.46"/>
    </edge>
    <edge id=":11_1" function="internal">
        <lane id=":11_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="27.22" shape="136.29,350.65 128.12,349.76 121.31,347.85 115.85,344.90 111.73,340.92"/>
    </edge>
    <edge id=":11_2" function="internal">
        <lane id=":11_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.43" length="19.74" shape="136.29,350.65 131.00,349.12 127.88,345.69 127.49,341.32 130.39,336.99"/>
    </edge>
    <edge id=":11_3" function="internal">
        <lane id=":11_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.46" length="9.88" shape="134.52,341.88 132.31,344.19 131.90,345.89 133.27,346.98 136.42,347.45"/>
    </edge>
    <edge id=":11_4" function="internal">
        <lane id=":11_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="21.49" shape="134.52,341.88 128.98,345.99 124.04,349.04 120.01,351.66 117.18,354.46"/>
    </edge>
    <edge id=":11_5" function="internal">
        <lane id=":11_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="23.72" shape="132.46,339.44 126.18,343.73 120.63,345.41 115.82,344.47 111.73,340.92"/>
    </edge>
    <edge id=":11_6" function="internal">
        <lane id=":11_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="16.15" shape="114.28,338.98 116.45,340.39 119.51,340.13 123.47,338.18 128.33,334.54"/>
    </edge>
    <edge id=":11_7" function="internal">
        <lane id=":11_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="24.42" shape="114.28,338.98 117.90,342.43 122.79,344.99 128.97,346.67 136.42,347.45"/>
    </edge>
    <edge id=":11_8" function="internal">
        <lane id=":11_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="16.84" shape="114.28,338.98 117.13,343.44 118.56,347.50 118.58,351.18 117.18,354.46"/>
    </edge>
    <edge id=":11_9" function="internal">
        <lane id=":11_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="12.84" shape="114.54,352.65 115.46,350.32 115.29,347.59 114.05,344.46 111.73,340.92"/>
    </edge>
    <edge id=":11_10" function="internal">
        <lane id=":11_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="22.60" shape="114.54,352.65 116.81,348.99 119.63,344.47 123.35,339.51 128.33,334.54"/>
        <lane id=":11_10_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="22.60" shape="114.54,352.65 117.13,349.37 120.66,345.69 125.09,341.58 130.39,336.99"/>
    </edge>
    <edge id=":11_12" function="internal">
        <lane id=":11_12_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="23.22" shape="114.54,352.65 117.43,350.10 122.04,348.38 128.37,347.50 136.42,347.45"/>
    </edge>
    <edge id=":110_0" function="internal">
        <lane id=":110_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="14.71" shape="426.57,776.97 423.00,775.98 419.42,775.33 415.78,774.96 412.07,774.84"/>
    </edge>
    <edge id=":110_1" function="internal">
        <lane id=":110_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="22.64" shape="426.57,776.97 423.06,774.94 419.80,771.25 416.79,765.90 414.04,758.90"/>
    </edge>
    <edge id=":110_2" function="internal">
        <lane id=":110_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="21.57" shape="426.57,776.97 423.35,774.78 421.56,770.82 421.19,765.08 422.26,757.58"/>
    </edge>
    <edge id=":110_3" function="internal">
        <lane id=":110_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="16.94" shape="425.39,758.25 424.41,764.47 424.45,769.16 425.51,772.31 427.58,773.93"/>
    </edge>
    <edge id=":110_4" function="internal">
        <lane id=":110_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="23.02" shape="425.39,758.25 423.23,765.53 420.29,770.72 416.57,773.82 412.07,774.84"/>
    </edge>
    <edge id=":110_5" function="internal">
        <lane id=":110_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.37" length="2.97" shape="425.39,758.25 423.91,760.82"/>
    </edge>
    <edge id=":110_12" function="internal">
        <lane id=":110_12_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.37" length="12.47" shape="423.91,760.82 423.34,761.80 419.98,763.13 416.48,762.19 414.04,758.90"/>
    </edge>
    <edge id=":110_6" function="internal">
        <lane id=":110_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.52" length="11.11" shape="417.07,757.88 418.57,761.37 419.94,762.48 421.17,761.22 422.26,757.58"/>
    </edge>
    <edge id=":110_7" function="internal">
        <lane id=":110_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="19.70" shape="417.07,757.88 419.51,764.19 422.07,768.97 424.76,772.21 427.58,773.93"/>
    </edge>
    <edge id=":110_8" function="internal">
        <lane id=":110_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="21.34" shape="417.07,757.88 418.90,765.32 418.68,770.63 416.40,773.80 412.07,774.84"/>
    </edge>
    <edge id=":110_9" function="internal">
        <lane id=":110_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.40" length="15.00" shape="412.09,771.64 414.55,770.86 415.70,768.47 415.53,764.49 414.04,758.90"/>
    </edge>
    <edge id=":110_10" function="internal">
        <lane id=":110_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="18.65" shape="412.09,771.64 415.42,770.78 418.22,768.15 420.50,763.75 422.26,757.58"/>
    </edge>
    <edge id=":110_11" function="internal">
        <lane id=":110_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="15.71" shape="412.09,771.64 415.95,771.79 419.93,772.21 423.86,772.92 427.58,773.93"/>
    </edge>
    <edge id=":113_0" function="internal">
        <lane id=":113_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.64" length="9.27" shape="370.49,953.10 368.81,950.86 367.13,950.12 365.46,950.86 363.78,953.10"/>
    </edge>
    <edge id=":113_1" function="internal">
        <lane id=":113_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="22.34" shape="370.49,953.10 367.06,948.25 362.94,944.66 358.14,942.33 352.64,941.28"/>
    </edge>
    <edge id=":113_2" function="internal">
        <lane id=":113_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="19.47" shape="370.49,953.10 367.78,947.01 367.31,942.33 369.07,939.06 373.05,937.22"/>
    </edge>
    <edge id=":113_3" function="internal">
        <lane id=":113_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.06" length="13.23" shape="373.75,940.34 371.47,941.54 370.63,943.81 371.23,947.14 373.28,951.54"/>
    </edge>
    <edge id=":113_4" function="internal">
        <lane id=":113_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="17.46" shape="373.75,940.34 370.17,941.66 366.86,943.97 363.80,947.26 360.99,951.54"/>
    </edge>
    <edge id=":113_5" function="internal">
        <lane id=":113_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="21.17" shape="373.75,940.34 369.09,941.00 363.24,941.35 357.36,941.44 352.64,941.28"/>
    </edge>
    <edge id=":113_6" function="internal">
        <lane id=":113_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="20.24" shape="352.87,938.09 357.44,938.26 363.00,938.20 368.54,937.86 373.05,937.22"/>
    </edge>
    <edge id=":113_7" function="internal">
        <lane id=":113_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="25.50" shape="352.87,938.09 359.17,939.29 364.67,941.93 369.38,946.02 373.28,951.54"/>
    </edge>
    <edge id=":113_8" function="internal">
        <lane id=":113_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.32" length="20.58" shape="352.87,938.09 359.03,939.33 362.43,941.99 363.08,946.06 360.99,951.54"/>
    </edge>
    <edge id=":113_9" function="internal">
        <lane id=":113_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.98" length="9.97" shape="355.41,948.40 356.64,945.46 356.59,943.29 355.25,941.90 352.64,941.28"/>
    </edge>
    <edge id=":113_10" function="internal">
        <lane id=":113_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="21.49" shape="355.41,948.40 358.25,944.60 362.14,941.47 367.07,939.01 373.05,937.22"/>
    </edge>
    <edge id=":113_11" function="internal">
        <lane id=":113_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.14" length="20.86" shape="358.20,949.97 361.80,945.32 365.52,944.04 369.34,946.11 373.28,951.54"/>
    </edge>
    <edge id=":116_0" function="internal">
        <lane id=":116_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="24.68" shape="439.72,1050.02 434.48,1050.36 427.39,1050.21 420.33,1049.64 415.16,1048.73"/>
    </edge>
    <edge id=":116_1" function="internal">
        <lane id=":116_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="27.20" shape="439.72,1050.02 433.25,1050.07 427.42,1047.97 422.25,1043.71 417.73,1037.32"/>
    </edge>
    <edge id=":116_2" function="internal">
        <lane id=":116_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="22.73" shape="439.72,1050.02 433.46,1050.07 429.68,1047.75 428.40,1043.06 429.61,1035.99"/>
    </edge>
    <edge id=":116_3" function="internal">
        <lane id=":116_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.52" length="12.21" shape="435.75,1037.82 434.83,1042.18 435.11,1045.14 436.56,1046.70 439.21,1046.87"/>
    </edge>
    <edge id=":116_4" function="internal">
        <lane id=":116_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="26.53" shape="435.75,1037.82 432.72,1044.34 428.28,1048.33 422.43,1049.79 415.16,1048.73"/>
    </edge>
    <edge id=":116_5" function="internal">
        <lane id=":116_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.21" length="23.83" shape="432.68,1036.91 429.77,1043.56 426.31,1045.84 422.30,1043.76 417.73,1037.32"/>
    </edge>
    <edge id=":116_6" function="internal">
        <lane id=":116_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.48" length="9.69" shape="420.52,1035.75 422.32,1038.25 423.93,1038.97 425.34,1037.92 426.55,1035.08"/>
    </edge>
    <edge id=":116_7" function="internal">
        <lane id=":116_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="23.27" shape="420.52,1035.75 424.42,1041.32 428.83,1045.02 433.76,1046.87 439.21,1046.87"/>
    </edge>
    <edge id=":116_8" function="internal">
        <lane id=":116_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.90" length="22.17" shape="420.52,1035.75 423.84,1043.08 424.05,1047.69 421.16,1049.57 415.16,1048.73"/>
    </edge>
    <edge id=":116_9" function="internal">
        <lane id=":116_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.12" length="12.64" shape="416.05,1045.66 419.01,1045.97 420.27,1044.68 419.84,1041.79 417.73,1037.32"/>
    </edge>
    <edge id=":116_10" function="internal">
        <lane id=":116_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="18.88" shape="416.05,1045.66 420.59,1046.13 424.36,1044.67 427.37,1041.29 429.61,1035.99"/>
    </edge>
    <edge id=":116_11" function="internal">
        <lane id=":116_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="23.27" shape="416.05,1045.66 421.00,1046.55 427.58,1047.09 434.18,1047.22 439.21,1046.87"/>
    </edge>
    <edge id=":118_0" function="internal">
        <lane id=":118_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="0.85" shape="506.03,21.90 505.78,21.90 505.60,21.89 505.43,21.87 505.19,21.83"/>
    </edge>
    <edge id=":118_1" function="internal">
        <lane id=":118_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="0.28" shape="505.70,18.68 505.78,18.69 505.84,18.69 505.89,18.70 505.98,18.70"/>
    </edge>
    <edge id=":122_0" function="internal">
        <lane id=":122_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="19.96" shape="568.37,126.09 565.93,129.88 562.61,134.20 559.13,138.41 556.15,141.83"/>
    </edge>
    <edge id=":122_1" function="internal">
        <lane id=":122_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="20.03" shape="568.37,126.09 566.19,128.67 562.56,131.02 557.47,133.16 550.94,135.06"/>
    </edge>
    <edge id=":122_2" function="internal">
        <lane id=":122_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="17.40" shape="550.17,131.96 556.06,130.28 560.59,128.48 563.76,126.58 565.56,124.57"/>
    </edge>
    <edge id=":122_3" function="internal">
        <lane id=":122_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.66" length="22.43" shape="550.17,131.96 557.60,130.83 561.07,132.10 560.59,135.77 556.15,141.83"/>
    </edge>
    <edge id=":122_4" function="internal">
        <lane id=":122_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.47" length="10.56" shape="553.76,139.71 555.85,136.86 556.07,135.13 554.44,134.53 550.94,135.06"/>
    </edge>
    <edge id=":122_5" function="internal">
        <lane id=":122_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="19.23" shape="553.76,139.71 556.66,136.39 560.01,132.38 563.18,128.26 565.56,124.57"/>
    </edge>
    <edge id=":124_0" function="internal">
        <lane id=":124_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="19.63" shape="517.06,231.56 512.64,231.04 507.30,230.89 501.95,231.02 497.48,231.33"/>
    </edge>
    <edge id=":124_1" function="internal">
        <lane id=":124_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="20.60" shape="517.06,231.56 512.69,230.14 507.54,227.76 502.54,225.04 498.60,222.58"/>
    </edge>
    <edge id=":124_2" function="internal">
        <lane id=":124_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.04" length="15.26" shape="517.06,231.56 513.29,230.15 511.00,227.74 510.20,224.35 510.88,219.98"/>
    </edge>
    <edge id=":124_3" function="internal">
        <lane id=":124_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.56" length="9.79" shape="513.95,220.88 513.48,223.75 513.95,225.97 515.36,227.52 517.70,228.43"/>
    </edge>
    <edge id=":124_4" function="internal">
        <lane id=":124_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="20.74" shape="513.95,220.88 511.92,224.95 508.50,228.05 503.69,230.17 497.48,231.33"/>
    </edge>
    <edge id=":124_5" function="internal">
        <lane id=":124_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.28" length="5.91" shape="513.95,220.88 511.87,224.81 510.56,225.45"/>
    </edge>
    <edge id=":124_12" function="internal">
        <lane id=":124_12_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.28" length="13.03" shape="510.56,225.45 508.62,226.40 504.20,225.66 498.60,222.58"/>
    </edge>
    <edge id=":124_6" function="internal">
        <lane id=":124_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.85" length="12.56" shape="500.42,219.95 504.34,222.19 507.39,222.95 509.57,222.21 510.88,219.98"/>
    </edge>
    <edge id=":124_7" function="internal">
        <lane id=":124_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="19.33" shape="500.42,219.95 504.17,222.32 508.77,224.87 513.51,227.08 517.70,228.43"/>
    </edge>
    <edge id=":124_8" function="internal">
        <lane id=":124_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.50" length="20.59" shape="500.42,219.95 505.54,224.30 506.76,227.65 504.08,230.00 497.48,231.33"/>
    </edge>
    <edge id=":124_9" function="internal">
        <lane id=":124_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.46" length="10.06" shape="497.17,228.15 500.39,227.49 501.71,226.35 501.11,224.71 498.60,222.58"/>
    </edge>
    <edge id=":124_10" function="internal">
        <lane id=":124_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="16.93" shape="497.17,228.15 502.40,227.21 506.42,225.54 509.25,223.13 510.88,219.98"/>
    </edge>
    <edge id=":124_11" function="internal">
        <lane id=":124_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="20.57" shape="497.17,228.15 501.79,227.85 507.47,227.73 513.13,227.89 517.70,228.43"/>
    </edge>
    <edge id=":13_0" function="internal">
        <lane id=":13_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="22.87" shape="49.44,439.75 45.10,436.10 44.01,431.89 46.17,427.12 51.58,421.78"/>
    </edge>
    <edge id=":13_1" function="internal">
        <lane id=":13_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.84" length="9.13" shape="53.58,424.28 51.75,426.22 51.23,428.05 52.03,429.77 54.15,431.39"/>
        <lane id=":13_1_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.73" length="12.59" shape="53.58,424.28 50.64,427.20 49.49,429.82 50.14,432.14 52.58,434.17"/>
    </edge>
    <edge id=":131_0" function="internal">
        <lane id=":131_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.93" length="12.15" shape="474.48,470.53 472.63,468.85 470.16,468.21 467.06,468.60 463.35,470.01"/>
    </edge>
    <edge id=":131_1" function="internal">
        <lane id=":131_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="18.24" shape="474.48,470.53 472.45,467.46 470.51,464.08 468.43,459.90 465.97,454.44"/>
    </edge>
    <edge id=":131_2" function="internal">
        <lane id=":131_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="4.63" shape="474.48,470.53 473.04,467.00 473.08,466.18"/>
    </edge>
    <edge id=":131_12" function="internal">
        <lane id=":131_12_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="14.88" shape="473.08,466.18 473.24,462.85 475.10,458.08 478.60,452.70"/>
    </edge>
    <edge id=":131_3" function="internal">
        <lane id=":131_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="15.49" shape="481.14,454.63 478.18,459.08 476.52,462.91 476.16,466.11 477.10,468.69"/>
    </edge>
    <edge id=":131_4" function="internal">
        <lane id=":131_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="23.62" shape="481.14,454.63 477.72,458.41 472.80,463.00 467.60,467.26 463.35,470.01"/>
    </edge>
    <edge id=":131_5" function="internal">
        <lane id=":131_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.14" length="20.49" shape="481.14,454.63 476.60,459.36 472.56,460.90 469.01,459.26 465.97,454.44"/>
    </edge>
    <edge id=":131_6" function="internal">
        <lane id=":131_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.68" length="9.23" shape="471.84,451.88 473.27,454.25 474.87,455.17 476.65,454.66 478.60,452.70"/>
    </edge>
    <edge id=":131_7" function="internal">
        <lane id=":131_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="17.68" shape="471.84,451.88 473.74,457.34 474.71,461.78 475.56,465.47 477.10,468.69"/>
    </edge>
    <edge id=":131_8" function="internal">
        <lane id=":131_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="4.97" shape="468.91,453.16 470.28,457.94"/>
    </edge>
    <edge id=":131_13" function="internal">
        <lane id=":131_13_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="15.09" shape="470.28,457.94 470.47,458.62 470.07,463.24 467.69,467.04 463.35,470.01"/>
    </edge>
    <edge id=":131_9" function="internal">
        <lane id=":131_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.70" length="12.70" shape="461.96,467.13 463.90,465.51 464.73,463.07 464.44,459.81 463.04,455.72"/>
    </edge>
    <edge id=":131_10" function="internal">
        <lane id=":131_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="22.12" shape="461.96,467.13 466.04,464.52 470.84,460.59 475.36,456.33 478.60,452.70"/>
    </edge>
    <edge id=":131_11" function="internal">
        <lane id=":131_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="16.68" shape="461.96,467.13 466.85,465.34 470.99,465.00 474.41,466.12 477.10,468.69"/>
    </edge>
    <edge id=":137_0" function="internal">
        <lane id=":137_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.23" length="14.35" shape="471.90,668.42 469.42,667.82 466.72,668.78 463.83,671.28 460.73,675.34"/>
    </edge>
    <edge id=":137_1" function="internal">
        <lane id=":137_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="17.70" shape="471.90,668.42 468.78,667.28 464.86,667.00 460.15,667.59 454.64,669.04"/>
    </edge>
    <edge id=":137_2" function="internal">
        <lane id=":137_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="15.96" shape="471.90,668.42 468.67,666.25 465.55,663.63 462.68,660.72 460.17,657.72"/>
    </edge>
    <edge id=":137_3" function="internal">
        <lane id=":137_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="14.71" shape="462.71,655.78 465.07,658.65 467.62,661.27 470.41,663.61 473.50,665.65"/>
    </edge>
    <edge id=":137_4" function="internal">
        <lane id=":137_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="21.02" shape="462.71,655.78 464.79,659.89 465.16,664.52 463.80,669.67 460.73,675.34"/>
    </edge>
    <edge id=":137_5" function="internal">
        <lane id=":137_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.26" length="19.19" shape="462.71,655.78 464.67,659.83 463.98,663.39 460.64,666.46 454.64,669.04"/>
    </edge>
    <edge id=":137_6" function="internal">
        <lane id=":137_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.83" length="12.69" shape="453.67,665.99 457.94,664.24 460.45,662.28 461.19,660.11 460.17,657.72"/>
    </edge>
    <edge id=":137_7" function="internal">
        <lane id=":137_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="20.34" shape="453.67,665.99 459.84,664.40 465.20,663.81 469.75,664.23 473.50,665.65"/>
    </edge>
    <edge id=":137_8" function="internal">
        <lane id=":137_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.53" length="20.97" shape="453.67,665.99 460.41,664.57 463.84,665.65 463.94,669.24 460.73,675.34"/>
    </edge>
    <edge id=":137_9" function="internal">
        <lane id=":137_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.46" length="10.16" shape="458.06,673.57 459.62,670.61 459.57,668.87 457.91,668.35 454.64,669.04"/>
    </edge>
    <edge id=":137_10" function="internal">
        <lane id=":137_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="17.05" shape="458.06,673.57 460.67,668.84 461.89,664.62 461.73,660.92 460.17,657.72"/>
    </edge>
    <edge id=":137_11" function="internal">
        <lane id=":137_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="19.19" shape="458.06,673.57 462.05,668.51 465.95,665.51 469.77,664.55 473.50,665.65"/>
    </edge>
    <edge id=":145_0" function="internal">
        <lane id=":145_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="14.83" shape="507.04,812.58 505.05,808.04 502.97,804.57 500.80,802.19 498.54,800.88"/>
    </edge>
    <edge id=":145_1" function="internal">
        <lane id=":145_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="22.43" shape="510.03,811.44 508.99,806.67 509.40,801.56 511.25,796.11 514.55,790.32"/>
    </edge>
    <edge id=":145_2" function="internal">
        <lane id=":145_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="4.99" shape="510.03,811.44 509.36,806.79 509.50,806.53"/>
    </edge>
    <edge id=":145_13" function="internal">
        <lane id=":145_13_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="16.34" shape="509.50,806.53 511.31,803.21 515.89,800.71 523.09,799.28"/>
    </edge>
    <edge id=":145_3" function="internal">
        <lane id=":145_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.79" length="11.91" shape="523.42,802.47 519.36,803.26 516.77,804.64 515.65,806.60 516.00,809.15"/>
    </edge>
    <edge id=":145_4" function="internal">
        <lane id=":145_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="25.00" shape="523.42,802.47 518.11,802.66 510.90,802.46 503.73,801.87 498.54,800.88"/>
    </edge>
    <edge id=":145_5" function="internal">
        <lane id=":145_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.16" length="22.70" shape="523.42,802.47 515.98,802.43 512.02,800.39 511.55,796.35 514.55,790.32"/>
    </edge>
    <edge id=":145_6" function="internal">
        <lane id=":145_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.52" length="9.51" shape="519.86,793.90 518.50,796.54 518.59,798.32 520.12,799.24 523.09,799.28"/>
    </edge>
    <edge id=":145_7" function="internal">
        <lane id=":145_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="16.30" shape="519.86,793.90 517.30,798.29 515.80,802.29 515.37,805.91 516.00,809.15"/>
        <lane id=":145_7_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="19.36" shape="517.21,792.11 514.28,797.20 512.60,801.92 512.18,806.29 513.01,810.29"/>
    </edge>
    <edge id=":145_9" function="internal">
        <lane id=":145_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="4.05" shape="517.21,792.11 514.62,795.23"/>
    </edge>
    <edge id=":145_14" function="internal">
        <lane id=":145_14_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="18.23" shape="514.62,795.23 512.94,797.24 508.41,800.42 503.61,801.63 498.54,800.88"/>
    </edge>
    <edge id=":145_10" function="internal">
        <lane id=":145_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="16.32" shape="499.55,797.85 502.18,797.88 505.11,796.34 508.35,793.22 511.90,788.53"/>
    </edge>
    <edge id=":145_11" function="internal">
        <lane id=":145_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="23.66" shape="499.55,797.85 504.53,798.81 511.24,799.35 517.98,799.50 523.09,799.28"/>
    </edge>
    <edge id=":145_12" function="internal">
        <lane id=":145_12_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="18.96" shape="499.55,797.85 504.13,799.87 507.90,802.62 510.86,806.09 513.01,810.29"/>
    </edge>
    <edge id=":148_0" function="internal">
        <lane id=":148_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="33.60" shape="437.53,959.26 435.68,945.15 433.55,935.25 431.14,929.57 428.45,928.09"/>
    </edge>
    <edge id=":148_1" function="internal">
        <lane id=":148_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="41.72" shape="437.53,959.26 436.68,943.31 437.98,931.77 441.43,924.64 447.02,921.93"/>
    </edge>
    <edge id=":148_2" function="internal">
        <lane id=":148_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.75" length="19.25" shape="440.71,958.93 442.05,954.22 446.02,951.86 450.71,952.27 454.25,955.85"/>
    </edge>
    <edge id=":148_3" function="internal">
        <lane id=":148_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.04" length="15.02" shape="451.31,957.13 448.89,952.28 447.38,950.84 446.77,952.84 447.07,958.26"/>
    </edge>
    <edge id=":148_4" function="internal">
        <lane id=":148_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="38.60" shape="451.31,957.13 444.78,943.65 438.80,934.32 433.35,929.13 428.45,928.09"/>
    </edge>
    <edge id=":148_5" function="internal">
        <lane id=":148_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="38.75" shape="451.31,957.13 446.06,944.11 442.85,933.02 442.80,925.18 447.02,921.93"/>
    </edge>
    <edge id=":148_6" function="internal">
        <lane id=":148_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="32.99" shape="447.26,925.13 445.35,927.22 445.89,933.04 448.85,942.59 454.25,955.85"/>
    </edge>
    <edge id=":148_7" function="internal">
        <lane id=":148_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="34.99" shape="447.26,925.13 444.48,927.41 442.99,933.75 442.80,944.14 443.89,958.59"/>
    </edge>
    <edge id=":148_8" function="internal">
        <lane id=":148_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="19.05" shape="447.26,925.13 442.90,925.59 437.81,926.34 432.74,927.22 428.45,928.09"/>
    </edge>
    <edge id=":148_9" function="internal">
        <lane id=":148_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="19.52" shape="427.75,924.97 432.12,924.09 437.34,923.18 442.59,922.41 447.02,921.93"/>
    </edge>
    <edge id=":148_10" function="internal">
        <lane id=":148_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="42.87" shape="427.75,924.97 433.84,925.91 440.29,931.37 447.09,941.35 454.25,955.85"/>
    </edge>
    <edge id=":148_11" function="internal">
        <lane id=":148_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="40.85" shape="427.75,924.97 434.29,926.36 438.85,933.19 441.89,944.32 443.89,958.59"/>
    </edge>
    <edge id=":152_0" function="internal">
        <lane id=":152_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="15.78" shape="513.68,1044.19 497.91,1044.56"/>
    </edge>
    <edge id=":152_1" function="internal">
        <lane id=":152_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="16.23" shape="513.68,1044.19 510.46,1043.67 507.21,1042.05 503.93,1039.32 500.62,1035.48"/>
    </edge>
    <edge id=":152_2" function="internal">
        <lane id=":152_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="13.25" shape="503.18,1033.55 505.95,1036.83 508.62,1039.16 511.19,1040.54 513.65,1040.99"/>
    </edge>
    <edge id=":152_3" function="internal">
        <lane id=":152_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.38" length="17.53" shape="503.18,1033.55 505.85,1038.22 505.87,1041.61 503.22,1043.72 497.91,1044.56"/>
    </edge>
    <edge id=":152_4" function="internal">
        <lane id=":152_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.58" length="9.36" shape="497.81,1041.36 500.65,1040.91 502.06,1039.78 502.05,1037.97 500.62,1035.48"/>
    </edge>
    <edge id=":152_5" function="internal">
        <lane id=":152_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="15.84" shape="497.81,1041.36 513.65,1040.99"/>
    </edge>
    <edge id=":155_0" function="internal">
        <lane id=":155_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.43" length="10.13" shape="621.02,39.60 618.61,39.32 616.43,39.94 614.50,41.48 612.81,43.92"/>
    </edge>
    <edge id=":155_1" function="internal">
        <lane id=":155_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="14.49" shape="621.02,39.60 607.16,35.39"/>
    </edge>
    <edge id=":155_2" function="internal">
        <lane id=":155_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="14.42" shape="608.12,32.34 621.92,36.53"/>
    </edge>
    <edge id=":155_3" function="internal">
        <lane id=":155_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.70" length="14.97" shape="608.12,32.34 611.92,34.17 613.97,36.71 614.27,39.96 612.81,43.92"/>
    </edge>
    <edge id=":155_4" function="internal">
        <lane id=":155_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.13" length="9.06" shape="610.00,42.40 610.88,40.00 610.70,38.03 609.46,36.50 607.16,35.39"/>
    </edge>
    <edge id=":155_5" function="internal">
        <lane id=":155_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="14.53" shape="610.00,42.40 612.38,39.01 615.16,36.90 618.34,36.07 621.92,36.53"/>
    </edge>
    <edge id=":16_0" function="internal">
        <lane id=":16_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.46" length="9.91" shape="189.82,278.15 188.57,275.20 187.18,274.14 185.65,274.98 183.97,277.72"/>
    </edge>
    <edge id=":16_1" function="internal">
        <lane id=":16_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="30.50" shape="189.82,278.15 188.63,272.76 187.64,264.85 187.44,256.03 188.63,247.93"/>
    </edge>
    <edge id=":16_2" function="internal">
        <lane id=":16_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="26.35" shape="189.82,278.15 188.37,270.10 189.54,264.11 193.31,260.20 199.68,258.36"/>
    </edge>
    <edge id=":16_3" function="internal">
        <lane id=":16_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.27" length="17.43" shape="200.35,264.72 195.80,265.93 193.03,268.42 192.06,272.18 192.89,277.22"/>
    </edge>
    <edge id=":16_4" function="internal">
        <lane id=":16_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="21.88" shape="200.35,264.72 195.29,265.96 190.88,268.54 187.11,272.46 183.97,277.72"/>
        <lane id=":16_4_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="25.17" shape="200.02,261.54 194.13,262.96 189.01,265.90 184.66,270.36 181.08,276.35"/>
    </edge>
    <edge id=":16_6" function="internal">
        <lane id=":16_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="22.75" shape="200.02,261.54 193.38,261.31 189.27,258.97 187.69,254.51 188.63,247.93"/>
    </edge>
    <edge id=":16_7" function="internal">
        <lane id=":16_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.83" length="9.13" shape="194.78,249.71 194.40,252.35 195.04,254.14 196.69,255.08 199.35,255.18"/>
    </edge>
    <edge id=":16_8" function="internal">
        <lane id=":16_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="27.79" shape="194.78,249.71 193.11,257.39 192.25,265.28 192.18,272.26 192.89,277.22"/>
    </edge>
    <edge id=":16_9" function="internal">
        <lane id=":16_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="29.79" shape="194.78,249.71 192.52,256.87 189.94,263.93 187.08,270.88 183.97,277.72"/>
        <lane id=":16_9_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="29.79" shape="191.71,248.82 189.48,255.91 186.96,262.80 184.16,269.59 181.08,276.35"/>
    </edge>
    <edge id=":16_11" function="internal">
        <lane id=":16_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="28.77" shape="175.30,273.61 178.32,267.00 180.99,260.54 183.38,253.98 185.56,247.04"/>
        <lane id=":16_11_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="28.77" shape="178.19,274.98 181.24,268.29 183.97,261.67 186.43,254.94 188.63,247.93"/>
    </edge>
    <edge id=":16_13" function="internal">
        <lane id=":16_13_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="6.20" shape="178.19,274.98 181.38,269.67"/>
    </edge>
    <edge id=":16_14" function="internal">
        <lane id=":16_14_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.42" length="2.53" shape="178.19,274.98 179.86,273.08"/>
    </edge>
    <edge id=":16_15" function="internal">
        <lane id=":16_15_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="22.25" shape="181.38,269.67 182.22,268.27 187.14,263.27 192.97,259.96 199.68,258.36"/>
    </edge>
    <edge id=":16_16" function="internal">
        <lane id=":16_16_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.42" length="17.22" shape="179.86,273.08 181.64,271.07 185.97,270.34 190.08,272.49 192.89,277.22"/>
    </edge>
    <edge id=":161_0" function="internal">
        <lane id=":161_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="14.57" shape="616.94,261.55 615.12,256.96 613.13,253.55 610.97,251.30 608.64,250.22"/>
    </edge>
    <edge id=":161_1" function="internal">
        <lane id=":161_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="21.39" shape="616.94,261.55 616.28,257.31 617.01,252.58 619.11,247.36 622.58,241.64"/>
    </edge>
    <edge id=":161_2" function="internal">
        <lane id=":161_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.21" length="19.31" shape="619.97,260.53 619.16,255.46 620.65,251.95 624.44,250.00 630.53,249.61"/>
    </edge>
    <edge id=":161_3" function="internal">
        <lane id=":161_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.84" length="9.13" shape="630.36,252.81 627.71,253.03 626.11,254.06 625.55,255.88 626.04,258.49"/>
    </edge>
    <edge id=":161_4" function="internal">
        <lane id=":161_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="21.88" shape="630.36,252.81 625.55,252.43 619.46,251.79 613.40,251.01 608.64,250.22"/>
    </edge>
    <edge id=":161_5" function="internal">
        <lane id=":161_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.72" length="18.71" shape="630.36,252.81 624.25,251.81 620.91,249.61 620.36,246.23 622.58,241.64"/>
    </edge>
    <edge id=":161_6" function="internal">
        <lane id=":161_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.07" length="10.99" shape="625.20,243.48 624.06,245.97 624.57,247.83 626.72,249.04 630.53,249.61"/>
    </edge>
    <edge id=":161_7" function="internal">
        <lane id=":161_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="16.81" shape="625.20,243.48 623.15,247.23 622.09,251.15 622.05,255.25 623.00,259.51"/>
    </edge>
    <edge id=":161_8" function="internal">
        <lane id=":161_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="19.03" shape="625.20,243.48 621.85,247.22 617.97,249.59 613.57,250.59 608.64,250.22"/>
    </edge>
    <edge id=":161_9" function="internal">
        <lane id=":161_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="15.29" shape="609.28,247.09 613.23,247.38 616.76,246.57 619.88,244.66 622.58,241.64"/>
    </edge>
    <edge id=":161_10" function="internal">
        <lane id=":161_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="21.41" shape="609.28,247.09 613.96,247.86 619.87,248.62 625.79,249.24 630.53,249.61"/>
    </edge>
    <edge id=":161_11" function="internal">
        <lane id=":161_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="19.43" shape="609.28,247.09 613.98,248.65 617.84,251.24 620.84,254.86 623.00,259.51"/>
    </edge>
    <edge id=":163_0" function="internal">
        <lane id=":163_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.91" length="9.66" shape="564.03,356.29 562.30,353.84 560.51,352.83 558.64,353.26 556.71,355.12"/>
    </edge>
    <edge id=":163_1" function="internal">
        <lane id=":163_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.40" length="16.97" shape="564.03,356.29 562.23,351.50 562.73,348.17 565.54,346.32 570.65,345.94"/>
    </edge>
    <edge id=":163_2" function="internal">
        <lane id=":163_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.65" length="9.26" shape="570.46,349.13 567.68,349.34 566.14,350.36 565.87,352.17 566.85,354.79"/>
    </edge>
    <edge id=":163_3" function="internal">
        <lane id=":163_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="15.64" shape="570.46,349.13 566.30,349.32 562.61,350.38 559.42,352.32 556.71,355.12"/>
    </edge>
    <edge id=":163_4" function="internal">
        <lane id=":163_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="18.77" shape="554.16,353.19 557.43,349.79 561.26,347.45 565.67,346.17 570.65,345.94"/>
    </edge>
    <edge id=":163_5" function="internal">
        <lane id=":163_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.56" length="16.70" shape="554.16,353.19 557.56,349.85 560.81,349.01 563.91,350.66 566.85,354.79"/>
    </edge>
    <edge id=":165_0" function="internal">
        <lane id=":165_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="22.34" shape="662.50,354.17 640.19,353.08"/>
    </edge>
    <edge id=":165_1" function="internal">
        <lane id=":165_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="21.67" shape="662.50,354.17 657.32,353.18 653.01,350.68 649.58,346.64 647.02,341.09"/>
    </edge>
    <edge id=":165_2" function="internal">
        <lane id=":165_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.88" length="20.11" shape="662.50,354.17 657.37,353.09 655.17,350.39 655.90,346.07 659.57,340.11"/>
    </edge>
    <edge id=":165_3" function="internal">
        <lane id=":165_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.25" length="12.09" shape="662.12,342.05 659.69,345.85 658.97,348.60 659.94,350.31 662.62,350.97"/>
    </edge>
    <edge id=":165_4" function="internal">
        <lane id=":165_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="25.59" shape="662.12,342.05 657.40,347.15 652.17,350.69 646.43,352.67 640.19,353.08"/>
    </edge>
    <edge id=":165_5" function="internal">
        <lane id=":165_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.13" length="21.41" shape="662.12,342.05 657.33,347.05 653.22,348.56 649.78,346.57 647.02,341.09"/>
    </edge>
    <edge id=":165_6" function="internal">
        <lane id=":165_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.60" length="9.33" shape="653.09,339.05 654.33,341.61 655.83,342.64 657.57,342.14 659.57,340.11"/>
    </edge>
    <edge id=":165_7" function="internal">
        <lane id=":165_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="16.06" shape="653.09,339.05 655.16,344.18 657.44,347.88 659.93,350.14 662.62,350.97"/>
    </edge>
    <edge id=":165_8" function="internal">
        <lane id=":165_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="20.89" shape="650.05,340.07 651.18,346.07 649.91,350.24 646.25,352.57 640.19,353.08"/>
    </edge>
    <edge id=":165_9" function="internal">
        <lane id=":165_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.29" length="10.80" shape="640.37,349.88 642.98,349.53 644.45,348.12 644.79,345.64 643.99,342.10"/>
    </edge>
    <edge id=":165_10" function="internal">
        <lane id=":165_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="22.46" shape="640.37,349.88 645.81,349.51 650.82,347.76 655.41,344.63 659.57,340.11"/>
    </edge>
    <edge id=":165_11" function="internal">
        <lane id=":165_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="22.28" shape="640.37,349.88 662.62,350.97"/>
    </edge>
    <edge id=":167_0" function="internal">
        <lane id=":167_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.51" length="10.98" shape="622.47,485.93 622.05,482.21 621.06,480.76 619.50,481.58 617.38,484.66"/>
    </edge>
    <edge id=":167_1" function="internal">
        <lane id=":167_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="29.73" shape="622.47,485.93 621.97,479.87 620.83,471.09 619.28,462.41 617.54,456.69"/>
    </edge>
    <edge id=":167_2" function="internal">
        <lane id=":167_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="26.87" shape="622.47,485.93 622.71,475.80 624.09,468.47 626.63,463.93 630.31,462.17"/>
    </edge>
    <edge id=":167_3" function="internal">
        <lane id=":167_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="22.17" shape="630.58,465.36 628.21,466.82 626.60,470.71 625.76,477.05 625.67,485.83"/>
    </edge>
    <edge id=":167_4" function="internal">
        <lane id=":167_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="24.41" shape="630.58,465.36 627.27,466.66 623.50,470.05 619.28,475.52 614.60,483.07"/>
    </edge>
    <edge id=":167_5" function="internal">
        <lane id=":167_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="16.64" shape="630.58,465.36 626.74,465.08 623.29,463.53 620.22,460.74 617.54,456.69"/>
    </edge>
    <edge id=":167_6" function="internal">
        <lane id=":167_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="12.90" shape="620.36,455.18 622.48,458.43 624.85,460.68 627.45,461.93 630.31,462.17"/>
    </edge>
    <edge id=":167_7" function="internal">
        <lane id=":167_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="31.18" shape="620.36,455.18 622.16,461.13 623.84,470.29 625.11,479.56 625.67,485.83"/>
    </edge>
    <edge id=":167_8" function="internal">
        <lane id=":167_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="29.51" shape="620.36,455.18 621.84,460.38 621.37,466.76 618.96,474.32 614.60,483.07"/>
    </edge>
    <edge id=":167_9" function="internal">
        <lane id=":167_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="25.16" shape="609.05,479.90 613.62,471.36 616.56,464.64 617.87,459.75 617.54,456.69"/>
    </edge>
    <edge id=":167_10" function="internal">
        <lane id=":167_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="28.72" shape="609.05,479.90 613.96,472.51 619.14,467.10 624.59,463.65 630.31,462.17"/>
    </edge>
    <edge id=":167_11" function="internal">
        <lane id=":167_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.13" length="19.68" shape="611.82,481.48 615.64,478.08 620.16,478.01 623.97,480.77 625.67,485.83"/>
    </edge>
    <edge id=":169_0" function="internal">
        <lane id=":169_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="27.29" shape="561.50,568.50 553.32,568.17 546.50,566.54 541.03,563.62 536.93,559.39"/>
    </edge>
    <edge id=":169_1" function="internal">
        <lane id=":169_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.44" length="19.74" shape="561.50,568.50 556.10,567.39 552.71,564.23 551.97,559.91 554.51,555.36"/>
    </edge>
    <edge id=":169_2" function="internal">
        <lane id=":169_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.46" length="9.86" shape="559.03,559.89 557.03,562.36 556.76,564.09 558.21,565.07 561.38,565.30"/>
    </edge>
    <edge id=":169_3" function="internal">
        <lane id=":169_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="23.50" shape="556.77,557.62 550.88,562.37 545.61,564.25 540.96,563.25 536.93,559.39"/>
    </edge>
    <edge id=":169_4" function="internal">
        <lane id=":169_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.79" length="15.16" shape="539.55,557.55 541.61,559.08 544.42,558.85 547.96,556.85 552.25,553.09"/>
    </edge>
    <edge id=":169_5" function="internal">
        <lane id=":169_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="24.11" shape="539.55,557.55 543.11,561.16 547.93,563.65 554.02,565.03 561.38,565.30"/>
    </edge>
    <edge id=":173_0" function="internal">
        <lane id=":173_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="22.07" shape="634.64,571.07 628.00,568.88 622.28,567.12 617.41,566.01 613.31,565.76"/>
    </edge>
    <edge id=":173_1" function="internal">
        <lane id=":173_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="3.29" shape="635.64,568.03 632.69,566.56"/>
    </edge>
    <edge id=":173_2" function="internal">
        <lane id=":173_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.19" length="3.08" shape="635.64,568.03 632.90,566.61"/>
    </edge>
    <edge id=":173_12" function="internal">
        <lane id=":173_12_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="18.28" shape="632.69,566.56 630.86,565.65 627.39,562.07 625.24,557.30 624.39,551.34"/>
    </edge>
    <edge id=":173_13" function="internal">
        <lane id=":173_13_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.19" length="16.53" shape="632.90,566.61 630.95,565.59 629.02,562.28 629.85,558.08 633.43,552.99"/>
    </edge>
    <edge id=":173_3" function="internal">
        <lane id=":173_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.80" length="9.15" shape="635.81,555.13 634.31,557.36 634.11,559.24 635.22,560.76 637.63,561.95"/>
    </edge>
    <edge id=":173_4" function="internal">
        <lane id=":173_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="25.12" shape="635.81,555.13 631.59,558.32 625.18,561.72 618.46,564.49 613.31,565.76"/>
    </edge>
    <edge id=":173_5" function="internal">
        <lane id=":173_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.48" length="19.88" shape="635.81,555.13 630.99,559.47 627.48,560.29 625.28,557.58 624.39,551.34"/>
    </edge>
    <edge id=":173_6" function="internal">
        <lane id=":173_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.52" length="10.06" shape="627.59,551.25 628.04,554.35 629.17,555.68 630.96,555.23 633.43,552.99"/>
    </edge>
    <edge id=":173_7" function="internal">
        <lane id=":173_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="17.63" shape="627.59,551.25 628.27,556.18 630.01,560.12 632.80,563.05 636.64,564.99"/>
    </edge>
    <edge id=":173_8" function="internal">
        <lane id=":173_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="23.02" shape="627.59,551.25 626.84,557.23 624.22,561.64 619.71,564.49 613.31,565.76"/>
    </edge>
    <edge id=":173_9" function="internal">
        <lane id=":173_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="18.00" shape="613.10,562.57 618.15,561.58 621.72,559.38 623.80,555.96 624.39,551.34"/>
    </edge>
    <edge id=":173_10" function="internal">
        <lane id=":173_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="22.73" shape="613.10,562.57 617.91,561.46 623.88,559.05 629.55,556.01 633.43,552.99"/>
    </edge>
    <edge id=":173_11" function="internal">
        <lane id=":173_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="23.80" shape="613.10,562.57 617.54,562.37 623.17,562.48 629.65,563.25 636.64,564.99"/>
    </edge>
    <edge id=":176_0" function="internal">
        <lane id=":176_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.70" length="9.02" shape="572.33,725.92 570.05,725.03 567.98,725.05 566.13,725.96 564.49,727.78"/>
        <lane id=":176_0_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.16" length="13.89" shape="573.89,723.14 570.39,721.77 567.21,721.78 564.36,723.19 561.84,725.99"/>
    </edge>
    <edge id=":176_2" function="internal">
        <lane id=":176_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="20.69" shape="573.89,723.14 555.60,713.47"/>
    </edge>
    <edge id=":176_3" function="internal">
        <lane id=":176_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="21.04" shape="557.03,710.60 560.82,711.94 565.44,713.08 570.86,714.72 577.03,717.56"/>
        <lane id=":176_3_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="21.04" shape="557.03,710.60 575.46,720.35"/>
    </edge>
    <edge id=":176_5" function="internal">
        <lane id=":176_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="18.97" shape="557.03,710.60 561.59,713.69 563.92,717.28 564.00,721.38 561.84,725.99"/>
    </edge>
    <edge id=":176_6" function="internal">
        <lane id=":176_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.67" length="10.51" shape="556.53,722.41 558.08,719.47 558.44,717.00 557.62,715.00 555.60,713.47"/>
    </edge>
    <edge id=":176_7" function="internal">
        <lane id=":176_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="23.61" shape="556.53,722.41 560.82,717.65 565.66,715.26 571.07,715.23 577.03,717.56"/>
        <lane id=":176_7_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="18.75" shape="559.19,724.20 562.59,720.42 566.44,718.52 570.73,718.50 575.46,720.35"/>
    </edge>
    <edge id=":180_0" function="internal">
        <lane id=":180_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="24.09" shape="657.08,782.14 652.69,784.79 646.36,787.50 639.82,789.70 634.77,790.81"/>
    </edge>
    <edge id=":180_1" function="internal">
        <lane id=":180_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="20.39" shape="657.08,782.14 652.50,784.97 648.06,785.48 643.76,783.67 639.61,779.53"/>
    </edge>
    <edge id=":180_2" function="internal">
        <lane id=":180_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.41" length="12.52" shape="644.68,775.62 647.57,778.80 650.26,780.54 652.73,780.85 654.99,779.71"/>
    </edge>
    <edge id=":180_3" function="internal">
        <lane id=":180_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.14" length="20.90" shape="642.14,777.58 645.01,782.73 644.74,786.65 641.32,789.35 634.77,790.81"/>
    </edge>
    <edge id=":180_4" function="internal">
        <lane id=":180_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.64" length="9.27" shape="634.43,787.63 637.16,786.98 638.51,785.74 638.48,783.90 637.07,781.48"/>
    </edge>
    <edge id=":180_5" function="internal">
        <lane id=":180_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="22.19" shape="634.43,787.63 639.21,786.63 645.16,784.70 650.88,782.25 654.99,779.71"/>
    </edge>
    <edge id=":182_0" function="internal">
        <lane id=":182_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="21.03" shape="572.17,925.53 568.88,921.48 564.78,918.72 559.87,917.25 554.14,917.06"/>
    </edge>
    <edge id=":182_1" function="internal">
        <lane id=":182_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="23.43" shape="572.17,925.53 569.47,922.12 565.64,918.14 561.24,913.42 556.81,907.78"/>
        <lane id=":182_1_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="23.43" shape="572.17,925.53 559.45,905.96"/>
    </edge>
    <edge id=":182_3" function="internal">
        <lane id=":182_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.44" length="19.63" shape="572.17,925.53 569.48,919.82 569.76,916.33 573.03,915.05 579.27,915.99"/>
    </edge>
    <edge id=":182_4" function="internal">
        <lane id=":182_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.47" length="9.82" shape="578.45,919.09 575.33,918.62 573.70,919.26 573.55,921.00 574.90,923.86"/>
    </edge>
    <edge id=":182_5" function="internal">
        <lane id=":182_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="24.44" shape="578.45,919.09 573.31,918.18 566.35,917.46 559.36,917.04 554.14,917.06"/>
    </edge>
    <edge id=":182_6" function="internal">
        <lane id=":182_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="23.54" shape="578.45,919.09 574.24,917.65 569.26,915.13 564.13,911.30 559.45,905.96"/>
    </edge>
    <edge id=":182_7" function="internal">
        <lane id=":182_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="20.34" shape="564.71,902.33 568.70,907.75 572.30,911.76 575.75,914.47 579.27,915.99"/>
    </edge>
    <edge id=":182_8" function="internal">
        <lane id=":182_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="23.86" shape="564.71,902.33 568.33,908.56 570.96,914.58 573.00,919.85 574.90,923.86"/>
    </edge>
    <edge id=":182_9" function="internal">
        <lane id=":182_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.14" length="20.66" shape="562.08,904.14 564.61,909.34 564.13,913.23 560.64,915.80 554.14,917.06"/>
    </edge>
    <edge id=":182_10" function="internal">
        <lane id=":182_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.66" length="9.24" shape="553.90,913.87 556.62,913.30 558.01,912.09 558.07,910.25 556.81,907.78"/>
    </edge>
    <edge id=":182_11" function="internal">
        <lane id=":182_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="25.50" shape="553.90,913.87 559.29,913.87 566.64,914.31 573.97,915.07 579.27,915.99"/>
    </edge>
    <edge id=":182_12" function="internal">
        <lane id=":182_12_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="24.54" shape="553.90,913.87 560.54,914.10 566.26,915.83 571.04,919.09 574.90,923.86"/>
    </edge>
    <edge id=":188_0" function="internal">
        <lane id=":188_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="17.73" shape="647.26,1031.38 643.09,1031.29 638.40,1031.44 633.72,1031.83 629.60,1032.45"/>
    </edge>
    <edge id=":188_1" function="internal">
        <lane id=":188_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="4.84" shape="647.26,1031.38 642.49,1030.61"/>
    </edge>
    <edge id=":188_2" function="internal">
        <lane id=":188_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.40" length="4.18" shape="647.26,1031.38 643.16,1030.59"/>
    </edge>
    <edge id=":188_12" function="internal">
        <lane id=":188_12_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="13.86" shape="642.49,1030.61 642.36,1030.59 638.13,1028.83 634.57,1026.12 631.68,1022.44"/>
    </edge>
    <edge id=":188_13" function="internal">
        <lane id=":188_13_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.40" length="12.75" shape="643.16,1030.59 642.25,1030.41 639.68,1028.25 639.55,1024.89 641.86,1020.34"/>
    </edge>
    <edge id=":188_3" function="internal">
        <lane id=":188_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.65" length="9.26" shape="644.50,1022.15 643.24,1024.64 643.31,1026.48 644.71,1027.66 647.45,1028.19"/>
    </edge>
    <edge id=":188_4" function="internal">
        <lane id=":188_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="18.41" shape="644.50,1022.15 641.67,1025.36 637.83,1028.48 633.60,1031.01 629.60,1032.45"/>
    </edge>
    <edge id=":188_5" function="internal">
        <lane id=":188_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.57" length="16.65" shape="644.50,1022.15 641.13,1025.92 637.87,1027.22 634.72,1026.06 631.68,1022.44"/>
    </edge>
    <edge id=":188_6" function="internal">
        <lane id=":188_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.93" length="9.67" shape="634.41,1020.76 636.14,1022.80 637.96,1023.41 639.87,1022.59 641.86,1020.34"/>
    </edge>
    <edge id=":188_7" function="internal">
        <lane id=":188_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="15.62" shape="634.41,1020.76 636.81,1023.81 639.79,1026.07 643.34,1027.53 647.45,1028.19"/>
    </edge>
    <edge id=":188_8" function="internal">
        <lane id=":188_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.57" length="16.01" shape="634.41,1020.76 636.31,1025.08 636.15,1028.47 633.91,1030.93 629.60,1032.45"/>
    </edge>
    <edge id=":188_9" function="internal">
        <lane id=":188_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.94" length="9.35" shape="628.97,1029.31 631.46,1028.42 632.74,1026.98 632.82,1024.99 631.68,1022.44"/>
    </edge>
    <edge id=":188_10" function="internal">
        <lane id=":188_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="16.03" shape="628.97,1029.31 632.66,1028.08 636.20,1026.01 639.34,1023.35 641.86,1020.34"/>
    </edge>
    <edge id=":188_11" function="internal">
        <lane id=":188_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="18.55" shape="628.97,1029.31 633.23,1028.69 638.18,1028.27 643.15,1028.10 647.45,1028.19"/>
    </edge>
    <edge id=":19_0" function="internal">
        <lane id=":19_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="19.27" shape="218.95,351.67 213.17,348.97 208.50,347.02 204.51,345.97 200.80,346.00"/>
    </edge>
    <edge id=":19_1" function="internal">
        <lane id=":19_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="4.29" shape="220.31,348.78 216.57,346.66"/>
    </edge>
    <edge id=":19_2" function="internal">
        <lane id=":19_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.15" length="3.00" shape="220.31,348.78 217.82,347.10"/>
    </edge>
    <edge id=":19_12" function="internal">
        <lane id=":19_12_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="15.49" shape="216.57,346.66 215.50,346.05 211.68,342.83 208.85,339.11 207.01,334.91"/>
    </edge>
    <edge id=":19_13" function="internal">
        <lane id=":19_13_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.15" length="17.24" shape="217.82,347.10 215.68,345.66 214.14,342.09 215.70,338.07 220.36,333.59"/>
    </edge>
    <edge id=":19_3" function="internal">
        <lane id=":19_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.71" length="9.20" shape="222.29,336.14 220.35,338.08 219.82,339.86 220.71,341.49 223.02,342.98"/>
    </edge>
    <edge id=":19_4" function="internal">
        <lane id=":19_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="23.74" shape="222.29,336.14 217.95,338.84 211.90,341.90 205.68,344.54 200.80,346.00"/>
    </edge>
    <edge id=":19_5" function="internal">
        <lane id=":19_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.21" length="19.06" shape="222.29,336.14 216.79,339.51 212.41,340.43 209.15,338.89 207.01,334.91"/>
    </edge>
    <edge id=":19_6" function="internal">
        <lane id=":19_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.76" length="12.50" shape="210.07,333.98 211.40,336.22 213.56,336.90 216.54,336.02 220.36,333.59"/>
    </edge>
    <edge id=":19_7" function="internal">
        <lane id=":19_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="17.10" shape="210.07,333.98 211.65,337.55 214.11,340.73 217.45,343.50 221.66,345.88"/>
    </edge>
    <edge id=":19_8" function="internal">
        <lane id=":19_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="17.81" shape="210.07,333.98 210.62,338.47 209.26,341.97 205.99,344.48 200.80,346.00"/>
    </edge>
    <edge id=":19_9" function="internal">
        <lane id=":19_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.14" length="12.17" shape="200.27,342.84 203.96,341.80 206.31,340.13 207.32,337.83 207.01,334.91"/>
    </edge>
    <edge id=":19_10" function="internal">
        <lane id=":19_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="22.22" shape="200.27,342.84 204.93,341.48 210.67,339.04 216.24,336.20 220.36,333.59"/>
    </edge>
    <edge id=":19_11" function="internal">
        <lane id=":19_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="21.93" shape="200.27,342.84 204.42,342.37 209.42,342.46 215.19,343.50 221.66,345.88"/>
    </edge>
    <edge id=":191_0" function="internal">
        <lane id=":191_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.67" length="9.24" shape="724.58,75.27 722.62,73.31 720.84,72.80 719.25,73.74 717.85,76.14"/>
    </edge>
    <edge id=":191_1" function="internal">
        <lane id=":191_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="15.50" shape="724.58,75.27 722.06,72.37 719.11,69.74 715.84,67.60 712.33,66.15"/>
    </edge>
    <edge id=":191_2" function="internal">
        <lane id=":191_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.60" length="16.51" shape="724.58,75.27 722.08,70.95 721.85,67.45 723.87,64.77 728.14,62.92"/>
    </edge>
    <edge id=":191_3" function="internal">
        <lane id=":191_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.97" length="9.67" shape="728.96,66.01 726.53,67.09 725.41,68.67 725.61,70.75 727.12,73.33"/>
    </edge>
    <edge id=":191_4" function="internal">
        <lane id=":191_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="15.58" shape="728.96,66.01 725.37,67.42 722.32,69.58 719.82,72.48 717.85,76.14"/>
    </edge>
    <edge id=":191_5" function="internal">
        <lane id=":191_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="16.79" shape="728.96,66.01 725.00,66.77 720.63,67.09 716.27,66.90 712.33,66.15"/>
    </edge>
    <edge id=":191_6" function="internal">
        <lane id=":191_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="15.09" shape="713.22,63.08 716.90,63.82 720.67,64.01 724.45,63.69 728.14,62.92"/>
    </edge>
    <edge id=":191_7" function="internal">
        <lane id=":191_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="3.23" shape="713.22,63.08 716.18,64.36"/>
    </edge>
    <edge id=":191_8" function="internal">
        <lane id=":191_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.19" length="2.71" shape="713.22,63.08 715.65,64.27"/>
    </edge>
    <edge id=":191_12" function="internal">
        <lane id=":191_12_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="14.25" shape="716.18,64.36 716.99,64.71 720.83,67.24 724.34,70.25 727.12,73.33"/>
    </edge>
    <edge id=":191_13" function="internal">
        <lane id=":191_13_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.19" length="13.49" shape="715.65,64.27 716.89,64.87 718.88,67.65 719.21,71.41 717.85,76.14"/>
    </edge>
    <edge id=":191_9" function="internal">
        <lane id=":191_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.74" length="10.61" shape="714.90,74.90 715.86,71.68 715.75,69.15 714.58,67.30 712.33,66.15"/>
    </edge>
    <edge id=":191_10" function="internal">
        <lane id=":191_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="18.51" shape="714.90,74.90 717.22,70.59 720.20,67.15 723.84,64.60 728.14,62.92"/>
    </edge>
    <edge id=":191_11" function="internal">
        <lane id=":191_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.41" length="16.79" shape="714.90,74.90 717.45,70.55 720.33,68.84 723.56,69.77 727.12,73.33"/>
    </edge>
    <edge id=":193_0" function="internal">
        <lane id=":193_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.51" length="9.53" shape="681.48,172.74 680.39,169.96 679.00,168.85 677.31,169.41 675.32,171.64"/>
    </edge>
    <edge id=":193_1" function="internal">
        <lane id=":193_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="20.71" shape="681.48,172.74 680.84,168.15 680.80,162.42 681.36,156.72 682.51,152.26"/>
    </edge>
    <edge id=":193_2" function="internal">
        <lane id=":193_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="18.86" shape="681.48,172.74 680.78,167.25 681.90,163.10 684.83,160.29 689.58,158.83"/>
    </edge>
    <edge id=":193_3" function="internal">
        <lane id=":193_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.46" length="13.26" shape="690.02,162.00 686.77,163.03 684.78,165.03 684.05,168.00 684.57,171.94"/>
    </edge>
    <edge id=":193_4" function="internal">
        <lane id=":193_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="18.09" shape="690.02,162.00 685.79,163.07 681.93,165.03 678.44,167.89 675.32,171.64"/>
    </edge>
    <edge id=":193_5" function="internal">
        <lane id=":193_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.40" length="2.42" shape="690.02,162.00 687.60,162.02"/>
    </edge>
    <edge id=":193_12" function="internal">
        <lane id=":193_12_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.40" length="14.47" shape="687.60,162.02 684.93,162.04 681.99,160.43 681.18,157.17 682.51,152.26"/>
    </edge>
    <edge id=":193_6" function="internal">
        <lane id=":193_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.66" length="9.25" shape="685.46,153.49 684.73,156.18 685.18,157.97 686.79,158.85 689.58,158.83"/>
    </edge>
    <edge id=":193_7" function="internal">
        <lane id=":193_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="18.67" shape="685.46,153.49 684.33,157.64 683.82,162.63 683.91,167.66 684.57,171.94"/>
    </edge>
    <edge id=":193_8" function="internal">
        <lane id=":193_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="20.81" shape="685.46,153.49 683.47,157.70 680.74,162.76 677.84,167.72 675.32,171.64"/>
    </edge>
    <edge id=":193_9" function="internal">
        <lane id=":193_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="20.13" shape="672.70,169.81 675.16,165.99 677.95,161.23 680.56,156.37 682.51,152.26"/>
    </edge>
    <edge id=":193_10" function="internal">
        <lane id=":193_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="20.72" shape="672.70,169.81 676.25,165.54 680.25,162.29 684.69,160.05 689.58,158.83"/>
    </edge>
    <edge id=":193_11" function="internal">
        <lane id=":193_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.39" length="18.39" shape="672.70,169.81 676.53,165.51 679.79,164.43 682.47,166.57 684.57,171.94"/>
    </edge>
    <edge id=":196_0" function="internal">
        <lane id=":196_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="17.94" shape="790.38,147.72 772.65,150.42"/>
    </edge>
    <edge id=":196_1" function="internal">
        <lane id=":196_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="4.52" shape="790.38,147.72 785.86,147.77"/>
    </edge>
    <edge id=":196_2" function="internal">
        <lane id=":196_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.06" length="4.19" shape="790.38,147.72 786.19,147.64"/>
    </edge>
    <edge id=":196_12" function="internal">
        <lane id=":196_12_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="15.26" shape="785.86,147.77 781.54,146.39 777.44,143.58 773.55,139.34"/>
    </edge>
    <edge id=":196_13" function="internal">
        <lane id=":196_13_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.06" length="13.73" shape="786.19,147.64 785.92,147.63 783.04,145.63 781.72,141.72 781.98,135.90"/>
    </edge>
    <edge id=":196_3" function="internal">
        <lane id=":196_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.58" length="11.50" shape="785.14,136.38 784.91,140.34 785.61,143.03 787.26,144.43 789.85,144.56"/>
    </edge>
    <edge id=":196_4" function="internal">
        <lane id=":196_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="20.29" shape="785.14,136.38 783.64,141.97 781.05,146.17 777.39,148.99 772.65,150.42"/>
    </edge>
    <edge id=":196_5" function="internal">
        <lane id=":196_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.41" length="19.06" shape="785.14,136.38 783.55,142.23 781.08,144.67 777.75,143.71 773.55,139.34"/>
    </edge>
    <edge id=":196_6" function="internal">
        <lane id=":196_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.48" length="9.68" shape="776.09,137.40 778.22,139.62 779.92,140.11 781.17,138.87 781.98,135.90"/>
    </edge>
    <edge id=":196_7" function="internal">
        <lane id=":196_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="16.31" shape="776.09,137.40 779.35,140.99 782.73,143.38 786.23,144.57 789.85,144.56"/>
    </edge>
    <edge id=":196_8" function="internal">
        <lane id=":196_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.70" length="18.17" shape="776.09,137.40 779.12,142.46 779.56,146.32 777.40,148.97 772.65,150.42"/>
    </edge>
    <edge id=":196_9" function="internal">
        <lane id=":196_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.06" length="10.70" shape="772.20,147.25 774.79,146.41 775.88,144.81 775.46,142.45 773.55,139.34"/>
    </edge>
    <edge id=":196_10" function="internal">
        <lane id=":196_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="16.17" shape="772.20,147.25 775.89,146.11 778.75,143.84 780.78,140.43 781.98,135.90"/>
    </edge>
    <edge id=":196_11" function="internal">
        <lane id=":196_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="17.85" shape="772.20,147.25 789.85,144.56"/>
    </edge>
    <edge id=":198_0" function="internal">
        <lane id=":198_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.46" length="10.45" shape="706.96,269.00 705.67,265.76 704.32,264.66 702.92,265.69 701.47,268.86"/>
    </edge>
    <edge id=":198_1" function="internal">
        <lane id=":198_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="17.73" shape="706.96,269.00 704.93,263.60 702.45,259.68 699.51,257.26 696.12,256.32"/>
    </edge>
    <edge id=":198_2" function="internal">
        <lane id=":198_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="22.37" shape="706.96,269.00 700.91,247.47"/>
    </edge>
    <edge id=":198_3" function="internal">
        <lane id=":198_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="22.27" shape="704.01,246.66 710.03,268.10"/>
    </edge>
    <edge id=":198_4" function="internal">
        <lane id=":198_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="3.64" shape="704.01,246.66 704.28,250.29"/>
    </edge>
    <edge id=":198_5" function="internal">
        <lane id=":198_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.56" length="4.30" shape="704.01,246.66 704.50,250.94"/>
    </edge>
    <edge id=":198_12" function="internal">
        <lane id=":198_12_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="18.86" shape="704.28,250.29 704.38,251.51 703.83,257.80 702.74,264.08 701.47,268.86"/>
    </edge>
    <edge id=":198_13" function="internal">
        <lane id=":198_13_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.56" length="11.22" shape="704.50,250.94 704.51,251.10 703.37,254.19 700.57,255.93 696.12,256.32"/>
    </edge>
    <edge id=":198_6" function="internal">
        <lane id=":198_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.94" length="9.09" shape="696.29,253.13 698.90,252.90 700.54,251.88 701.21,250.07 700.91,247.47"/>
    </edge>
    <edge id=":198_7" function="internal">
        <lane id=":198_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="21.67" shape="696.29,253.13 700.71,254.25 704.47,257.12 707.58,261.74 710.03,268.10"/>
    </edge>
    <edge id=":198_8" function="internal">
        <lane id=":198_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="19.94" shape="696.29,253.13 700.55,254.32 702.83,257.34 703.14,262.18 701.47,268.86"/>
    </edge>
    <edge id=":198_9" function="internal">
        <lane id=":198_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.20" length="13.75" shape="698.45,267.80 699.77,262.90 699.82,259.36 698.60,257.16 696.12,256.32"/>
    </edge>
    <edge id=":198_10" function="internal">
        <lane id=":198_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="20.64" shape="698.45,267.80 699.71,263.31 700.77,257.68 701.29,252.02 700.91,247.47"/>
    </edge>
    <edge id=":198_11" function="internal">
        <lane id=":198_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.62" length="22.03" shape="698.45,267.80 701.52,261.12 704.47,258.95 707.31,261.27 710.03,268.10"/>
    </edge>
    <edge id=":2_0" function="internal">
        <lane id=":2_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="9.63" shape="87.12,163.12 84.44,163.74 82.20,164.71 80.38,166.04 78.99,167.71"/>
    </edge>
    <edge id=":2_1" function="internal">
        <lane id=":2_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.02" length="13.30" shape="87.12,163.12 83.52,163.16 80.68,162.07 78.58,159.86 77.25,156.51"/>
    </edge>
    <edge id=":2_2" function="internal">
        <lane id=":2_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.52" length="8.46" shape="80.36,155.75 81.21,157.88 82.54,159.29 84.35,159.98 86.64,159.96"/>
    </edge>
    <edge id=":2_3" function="internal">
        <lane id=":2_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="12.37" shape="80.36,155.75 80.92,159.15 80.88,162.27 80.24,165.13 78.99,167.71"/>
    </edge>
    <edge id=":2_4" function="internal">
        <lane id=":2_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="9.80" shape="76.28,166.01 77.23,164.01 77.71,161.76 77.72,159.26 77.25,156.51"/>
    </edge>
    <edge id=":2_5" function="internal">
        <lane id=":2_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="2.88" shape="76.28,166.01 78.10,163.77"/>
    </edge>
    <edge id=":2_6" function="internal">
        <lane id=":2_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="9.49" shape="78.10,163.77 80.43,162.02 83.28,160.75 86.64,159.96"/>
    </edge>
    <edge id=":204_0" function="internal">
        <lane id=":204_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="16.84" shape="741.77,350.17 739.01,353.11 736.33,356.59 733.98,360.29 732.19,363.90"/>
    </edge>
    <edge id=":204_1" function="internal">
        <lane id=":204_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="4.42" shape="741.77,350.17 738.31,352.92"/>
    </edge>
    <edge id=":204_2" function="internal">
        <lane id=":204_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.43" length="3.55" shape="741.77,350.17 738.89,352.24"/>
    </edge>
    <edge id=":204_12" function="internal">
        <lane id=":204_12_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="13.72" shape="738.31,352.92 738.05,353.13 734.07,355.19 729.83,356.36 725.34,356.62"/>
    </edge>
    <edge id=":204_13" function="internal">
        <lane id=":204_13_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.43" length="12.92" shape="738.89,352.24 737.80,353.02 734.49,353.44 731.83,351.41 729.83,346.95"/>
    </edge>
    <edge id=":204_3" function="internal">
        <lane id=":204_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.72" length="9.19" shape="732.90,346.05 734.02,348.54 735.50,349.67 737.35,349.44 739.57,347.84"/>
    </edge>
    <edge id=":204_4" function="internal">
        <lane id=":204_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="18.10" shape="732.90,346.05 733.65,350.21 733.79,355.04 733.30,359.84 732.19,363.90"/>
    </edge>
    <edge id=":204_5" function="internal">
        <lane id=":204_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.69" length="16.27" shape="732.90,346.05 733.64,350.83 732.63,354.19 729.86,356.12 725.34,356.62"/>
    </edge>
    <edge id=":204_6" function="internal">
        <lane id=":204_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.11" length="9.77" shape="725.46,353.43 728.11,353.11 729.73,351.93 730.30,349.88 729.83,346.95"/>
    </edge>
    <edge id=":204_7" function="internal">
        <lane id=":204_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="15.58" shape="725.46,353.43 729.30,353.19 732.94,352.18 736.36,350.40 739.57,347.84"/>
    </edge>
    <edge id=":204_8" function="internal">
        <lane id=":204_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.52" length="15.74" shape="725.46,353.43 729.95,354.24 732.57,356.26 733.32,359.48 732.19,363.90"/>
    </edge>
    <edge id=":204_9" function="internal">
        <lane id=":204_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.88" length="9.11" shape="729.23,362.69 729.88,360.13 729.45,358.26 727.94,357.09 725.34,356.62"/>
    </edge>
    <edge id=":204_10" function="internal">
        <lane id=":204_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="16.00" shape="729.23,362.69 730.33,358.95 730.77,354.88 730.60,350.78 729.83,346.95"/>
    </edge>
    <edge id=":204_11" function="internal">
        <lane id=":204_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="18.18" shape="729.23,362.69 731.14,358.90 733.75,354.82 736.69,350.96 739.57,347.84"/>
    </edge>
    <edge id=":207_0" function="internal">
        <lane id=":207_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="12.11" shape="694.68,473.39 691.33,473.52 688.56,474.46 686.36,476.21 684.74,478.77"/>
    </edge>
    <edge id=":207_1" function="internal">
        <lane id=":207_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="16.31" shape="694.68,473.39 690.74,472.98 686.59,472.33 682.48,471.47 678.66,470.44"/>
    </edge>
    <edge id=":207_2" function="internal">
        <lane id=":207_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.56" length="15.55" shape="694.68,473.39 690.30,472.43 687.75,470.34 687.03,467.12 688.13,462.78"/>
    </edge>
    <edge id=":207_3" function="internal">
        <lane id=":207_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.94" length="9.09" shape="691.09,464.00 690.45,466.53 690.87,468.42 692.36,469.64 694.92,470.20"/>
    </edge>
    <edge id=":207_4" function="internal">
        <lane id=":207_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="16.08" shape="691.09,464.00 684.74,478.77"/>
    </edge>
    <edge id=":207_5" function="internal">
        <lane id=":207_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="4.75" shape="691.09,464.00 688.91,467.82 688.64,468.04"/>
    </edge>
    <edge id=":207_12" function="internal">
        <lane id=":207_12_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="10.91" shape="688.64,468.04 686.11,470.17 682.69,471.04 678.66,470.44"/>
    </edge>
    <edge id=":207_6" function="internal">
        <lane id=":207_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.30" length="10.83" shape="679.61,467.38 682.35,467.78 684.68,467.14 686.61,465.48 688.13,462.78"/>
    </edge>
    <edge id=":207_7" function="internal">
        <lane id=":207_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="15.60" shape="679.61,467.38 683.31,468.39 687.18,469.20 691.09,469.81 694.92,470.20"/>
    </edge>
    <edge id=":207_8" function="internal">
        <lane id=":207_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.79" length="14.69" shape="679.61,467.38 683.31,469.14 685.40,471.62 685.88,474.83 684.74,478.77"/>
    </edge>
    <edge id=":207_9" function="internal">
        <lane id=":207_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.25" length="9.05" shape="681.82,477.45 682.52,475.03 682.23,473.05 680.94,471.52 678.66,470.44"/>
    </edge>
    <edge id=":207_10" function="internal">
        <lane id=":207_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="15.97" shape="681.82,477.45 688.13,462.78"/>
    </edge>
    <edge id=":207_11" function="internal">
        <lane id=":207_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="4.07" shape="681.82,477.45 683.99,474.01"/>
    </edge>
    <edge id=":207_13" function="internal">
        <lane id=":207_13_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="11.98" shape="683.99,474.01 686.90,471.65 690.54,470.38 694.92,470.20"/>
    </edge>
    <edge id=":212_0" function="internal">
        <lane id=":212_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.36" length="10.99" shape="749.38,601.52 746.97,602.10 745.19,603.62 744.04,606.09 743.51,609.49"/>
    </edge>
    <edge id=":212_1" function="internal">
        <lane id=":212_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="19.92" shape="749.38,601.52 745.46,602.14 741.00,603.07 735.70,603.37 729.24,602.12"/>
        <lane id=":212_1_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="19.92" shape="749.38,601.52 745.57,601.65 741.37,601.51 736.40,600.76 730.24,599.08"/>
    </edge>
    <edge id=":212_3" function="internal">
        <lane id=":212_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.50" length="17.43" shape="749.38,601.52 744.10,601.05 741.20,599.12 740.68,595.72 742.53,590.86"/>
    </edge>
    <edge id=":212_4" function="internal">
        <lane id=":212_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.78" length="9.77" shape="745.34,592.39 744.32,595.10 744.63,596.99 746.27,598.06 749.25,598.32"/>
    </edge>
    <edge id=":212_5" function="internal">
        <lane id=":212_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="17.60" shape="745.34,592.39 744.12,595.71 743.71,599.37 743.66,603.81 743.51,609.49"/>
        <lane id=":212_5_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="17.60" shape="745.34,592.39 743.62,595.65 742.11,599.19 740.97,603.57 740.32,609.32"/>
    </edge>
    <edge id=":212_7" function="internal">
        <lane id=":212_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="18.17" shape="745.34,592.39 742.38,596.51 738.88,599.01 734.83,599.86 730.24,599.08"/>
    </edge>
    <edge id=":212_8" function="internal">
        <lane id=":212_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.77" length="11.48" shape="732.24,593.00 735.79,593.82 738.69,593.74 740.93,592.75 742.53,590.86"/>
    </edge>
    <edge id=":212_9" function="internal">
        <lane id=":212_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="17.92" shape="732.24,593.00 737.76,595.04 742.04,596.78 745.67,597.97 749.25,598.32"/>
    </edge>
    <edge id=":212_10" function="internal">
        <lane id=":212_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="17.46" shape="731.24,596.04 735.42,598.06 738.32,600.94 739.95,604.69 740.32,609.32"/>
    </edge>
    <edge id=":212_11" function="internal">
        <lane id=":212_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.20" length="9.01" shape="733.93,608.97 733.74,606.59 732.90,604.65 731.40,603.16 729.24,602.12"/>
    </edge>
    <edge id=":212_12" function="internal">
        <lane id=":212_12_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="19.27" shape="737.12,609.14 737.85,602.89 739.12,598.08 740.75,594.23 742.53,590.86"/>
    </edge>
    <edge id=":212_13" function="internal">
        <lane id=":212_13_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="2.50" shape="737.12,609.14 737.64,606.70"/>
    </edge>
    <edge id=":212_14" function="internal">
        <lane id=":212_14_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="15.66" shape="737.64,606.70 738.09,604.59 740.43,601.27 744.15,599.18 749.25,598.32"/>
    </edge>
    <edge id=":216_0" function="internal">
        <lane id=":216_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.29" length="10.71" shape="725.09,732.12 723.71,729.63 721.85,728.59 719.52,729.01 716.73,730.88"/>
    </edge>
    <edge id=":216_1" function="internal">
        <lane id=":216_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="17.43" shape="725.09,732.12 723.89,728.65 723.02,724.97 722.78,720.60 723.48,715.04"/>
    </edge>
    <edge id=":216_2" function="internal">
        <lane id=":216_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.66" length="7.31" shape="725.09,732.12 724.18,727.38 725.09,725.06"/>
    </edge>
    <edge id=":216_12" function="internal">
        <lane id=":216_12_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.66" length="10.16" shape="725.09,725.06 725.42,724.21 728.79,722.63 734.31,722.62"/>
    </edge>
    <edge id=":216_3" function="internal">
        <lane id=":216_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.03" length="10.28" shape="733.94,725.79 730.55,725.77 728.45,726.63 727.64,728.39 728.11,731.04"/>
    </edge>
    <edge id=":216_4" function="internal">
        <lane id=":216_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="18.47" shape="733.94,725.79 729.14,725.67 724.68,726.48 720.54,728.22 716.73,730.88"/>
    </edge>
    <edge id=":216_5" function="internal">
        <lane id=":216_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="17.32" shape="733.94,725.79 728.65,724.57 725.15,722.38 723.43,719.20 723.48,715.04"/>
    </edge>
    <edge id=":216_6" function="internal">
        <lane id=":216_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.33" length="9.04" shape="729.76,716.32 729.61,718.82 730.32,720.70 731.89,721.97 734.31,722.62"/>
    </edge>
    <edge id=":216_7" function="internal">
        <lane id=":216_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="15.04" shape="729.76,716.32 728.64,721.02 727.75,724.64 727.45,727.77 728.11,731.04"/>
    </edge>
    <edge id=":216_8" function="internal">
        <lane id=":216_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="4.01" shape="726.62,715.68 725.42,719.51"/>
    </edge>
    <edge id=":216_13" function="internal">
        <lane id=":216_13_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="14.56" shape="725.42,719.51 724.85,721.35 722.42,725.39 719.62,728.38 716.73,730.88"/>
    </edge>
    <edge id=":216_9" function="internal">
        <lane id=":216_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="15.49" shape="714.65,728.46 716.92,725.93 718.35,723.00 719.35,719.28 720.35,714.41"/>
    </edge>
    <edge id=":216_10" function="internal">
        <lane id=":216_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="21.12" shape="714.65,728.46 719.01,725.40 723.74,723.41 728.84,722.48 734.31,722.62"/>
    </edge>
    <edge id=":216_11" function="internal">
        <lane id=":216_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.85" length="17.40" shape="714.65,728.46 719.08,725.53 722.80,724.98 725.81,726.82 728.11,731.04"/>
    </edge>
    <edge id=":219_0" function="internal">
        <lane id=":219_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.42" length="11.22" shape="696.19,961.72 693.71,958.78 691.42,957.43 689.34,957.66 687.45,959.48"/>
    </edge>
    <edge id=":219_1" function="internal">
        <lane id=":219_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="19.68" shape="696.19,961.72 693.26,958.33 689.22,954.78 684.83,951.69 680.83,949.73"/>
    </edge>
    <edge id=":219_2" function="internal">
        <lane id=":219_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="18.34" shape="696.19,961.72 693.48,956.64 693.01,952.46 694.77,949.18 698.77,946.80"/>
    </edge>
    <edge id=":219_3" function="internal">
        <lane id=":219_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.04" length="9.07" shape="701.04,952.79 698.78,954.03 697.65,955.63 697.67,957.59 698.82,959.90"/>
    </edge>
    <edge id=":219_4" function="internal">
        <lane id=":219_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="15.42" shape="701.04,952.79 696.32,954.38 692.65,955.59 689.77,957.07 687.45,959.48"/>
    </edge>
    <edge id=":219_5" function="internal">
        <lane id=":219_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="19.53" shape="699.91,949.79 693.83,951.43 688.80,951.62 684.56,950.88 680.83,949.73"/>
    </edge>
    <edge id=":219_6" function="internal">
        <lane id=":219_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="16.41" shape="681.84,946.69 685.26,947.31 688.70,946.91 692.67,945.68 697.64,943.81"/>
    </edge>
    <edge id=":219_7" function="internal">
        <lane id=":219_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="21.69" shape="681.84,946.69 686.10,948.85 691.04,952.35 695.63,956.32 698.82,959.90"/>
    </edge>
    <edge id=":219_8" function="internal">
        <lane id=":219_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.99" length="17.15" shape="681.84,946.69 686.58,948.96 689.09,951.84 689.38,955.35 687.45,959.48"/>
    </edge>
    <edge id=":219_9" function="internal">
        <lane id=":219_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.48" length="10.87" shape="684.81,957.67 685.95,955.15 685.66,952.99 683.95,951.18 680.83,949.73"/>
    </edge>
    <edge id=":219_10" function="internal">
        <lane id=":219_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="18.03" shape="684.81,957.67 687.02,954.67 689.75,951.86 693.50,949.24 698.77,946.80"/>
    </edge>
    <edge id=":219_11" function="internal">
        <lane id=":219_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.95" length="6.65" shape="684.81,957.67 688.01,954.41 690.05,953.99"/>
    </edge>
    <edge id=":219_12" function="internal">
        <lane id=":219_12_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.95" length="11.23" shape="690.05,953.99 691.42,953.70 695.02,955.53 698.82,959.90"/>
    </edge>
    <edge id=":22_0" function="internal">
        <lane id=":22_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.57" length="12.25" shape="134.51,504.58 130.90,502.32 128.11,501.68 126.11,502.68 124.91,505.31"/>
    </edge>
    <edge id=":22_1" function="internal">
        <lane id=":22_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="16.39" shape="134.51,504.58 131.65,502.50 128.82,500.46 125.68,497.87 121.93,494.14"/>
    </edge>
    <edge id=":22_2" function="internal">
        <lane id=":22_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.49" length="9.43" shape="134.51,504.58 129.70,500.01 128.90,497.33"/>
    </edge>
    <edge id=":22_12" function="internal">
        <lane id=":22_12_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.49" length="10.92" shape="128.90,497.33 128.68,496.61 131.44,494.38 137.99,493.32"/>
    </edge>
    <edge id=":22_3" function="internal">
        <lane id=":22_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.46" length="10.00" shape="138.17,496.51 134.95,497.03 133.60,498.13 134.10,499.80 136.46,502.04"/>
    </edge>
    <edge id=":22_4" function="internal">
        <lane id=":22_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="17.16" shape="138.17,496.51 133.07,497.30 129.17,499.03 126.45,501.70 124.91,505.31"/>
    </edge>
    <edge id=":22_5" function="internal">
        <lane id=":22_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="16.74" shape="138.17,496.51 132.15,496.65 127.44,496.30 124.03,495.46 121.93,494.14"/>
    </edge>
    <edge id=":22_6" function="internal">
        <lane id=":22_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="12.29" shape="126.62,489.78 128.71,491.49 131.31,492.65 134.40,493.26 137.99,493.32"/>
    </edge>
    <edge id=":22_7" function="internal">
        <lane id=":22_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="15.77" shape="126.62,489.78 129.85,493.70 132.06,496.93 134.00,499.65 136.46,502.04"/>
    </edge>
    <edge id=":22_8" function="internal">
        <lane id=":22_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="2.34" shape="124.27,491.96 125.43,493.99"/>
    </edge>
    <edge id=":22_13" function="internal">
        <lane id=":22_13_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="11.43" shape="125.43,493.99 125.92,496.90 125.75,500.67 124.91,505.31"/>
    </edge>
    <edge id=":22_9" function="internal">
        <lane id=":22_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="8.93" shape="121.80,504.59 122.07,502.30 121.79,500.16 120.96,498.16 119.58,496.31"/>
    </edge>
    <edge id=":22_10" function="internal">
        <lane id=":22_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="21.31" shape="121.80,504.59 123.71,499.95 127.05,496.53 131.81,494.32 137.99,493.32"/>
    </edge>
    <edge id=":22_11" function="internal">
        <lane id=":22_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.08" length="19.23" shape="121.80,504.59 123.73,500.03 126.81,498.08 131.06,498.75 136.46,502.04"/>
    </edge>
    <edge id=":223_0" function="internal">
        <lane id=":223_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="15.21" shape="753.87,1038.98 750.21,1038.05 746.44,1037.47 742.63,1037.12 738.84,1036.87"/>
    </edge>
    <edge id=":223_1" function="internal">
        <lane id=":223_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="3.19" shape="753.87,1038.98 751.02,1037.52"/>
    </edge>
    <edge id=":223_6" function="internal">
        <lane id=":223_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="13.01" shape="751.02,1037.52 750.43,1037.22 747.30,1034.52 744.52,1031.34 742.16,1028.12"/>
    </edge>
    <edge id=":223_2" function="internal">
        <lane id=":223_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="14.18" shape="744.79,1026.30 746.89,1029.33 749.10,1032.09 751.66,1034.36 754.84,1035.93"/>
    </edge>
    <edge id=":223_3" function="internal">
        <lane id=":223_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.38" length="17.97" shape="744.79,1026.30 747.38,1031.24 747.25,1034.65 744.41,1036.52 738.84,1036.87"/>
    </edge>
    <edge id=":223_4" function="internal">
        <lane id=":223_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.54" length="9.44" shape="739.04,1033.68 741.96,1033.50 743.46,1032.51 743.52,1030.72 742.16,1028.12"/>
    </edge>
    <edge id=":223_5" function="internal">
        <lane id=":223_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="16.00" shape="739.04,1033.68 742.94,1033.94 747.02,1034.35 751.06,1034.98 754.84,1035.93"/>
    </edge>
    <edge id=":226_0" function="internal">
        <lane id=":226_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.46" length="9.97" shape="802.77,57.55 800.76,55.01 799.14,54.37 797.91,55.61 797.09,58.74"/>
    </edge>
    <edge id=":226_1" function="internal">
        <lane id=":226_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="16.66" shape="802.77,57.55 799.64,53.49 796.34,50.87 792.87,49.69 789.23,49.97"/>
    </edge>
    <edge id=":226_2" function="internal">
        <lane id=":226_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.48" length="20.17" shape="802.77,57.55 799.85,51.67 800.04,48.10 803.34,46.86 809.75,47.93"/>
    </edge>
    <edge id=":226_3" function="internal">
        <lane id=":226_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.48" length="10.02" shape="808.88,51.01 805.71,50.49 804.09,51.11 804.01,52.90 805.47,55.84"/>
    </edge>
    <edge id=":226_4" function="internal">
        <lane id=":226_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.25" length="16.56" shape="808.88,51.01 804.33,50.43 800.85,51.52 798.44,54.29 797.09,58.74"/>
    </edge>
    <edge id=":226_5" function="internal">
        <lane id=":226_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="19.82" shape="808.88,51.01 804.46,50.10 799.06,49.50 793.66,49.40 789.23,49.97"/>
    </edge>
    <edge id=":226_6" function="internal">
        <lane id=":226_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="21.50" shape="788.40,46.87 793.10,46.31 799.08,46.41 805.06,47.02 809.75,47.93"/>
    </edge>
    <edge id=":226_7" function="internal">
        <lane id=":226_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="20.73" shape="788.40,46.87 793.12,46.46 797.53,47.82 801.65,50.94 805.47,55.84"/>
    </edge>
    <edge id=":226_8" function="internal">
        <lane id=":226_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.02" length="18.78" shape="788.40,46.87 793.06,46.52 796.05,48.38 797.40,52.46 797.09,58.74"/>
    </edge>
    <edge id=":226_9" function="internal">
        <lane id=":226_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.52" length="11.91" shape="793.93,58.26 794.21,54.01 793.52,51.21 791.86,49.86 789.23,49.97"/>
    </edge>
    <edge id=":226_10" function="internal">
        <lane id=":226_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="22.19" shape="793.93,58.26 795.73,52.30 798.97,48.60 803.64,47.14 809.75,47.93"/>
    </edge>
    <edge id=":226_11" function="internal">
        <lane id=":226_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.48" length="20.26" shape="793.93,58.26 795.60,51.89 798.09,49.36 801.38,50.68 805.47,55.84"/>
    </edge>
    <edge id=":229_0" function="internal">
        <lane id=":229_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="16.90" shape="865.34,131.67 861.92,133.80 857.90,135.59 853.70,136.97 849.75,137.86"/>
    </edge>
    <edge id=":229_1" function="internal">
        <lane id=":229_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="15.89" shape="865.34,131.67 861.85,133.46 858.43,133.50 855.08,131.78 851.79,128.30"/>
    </edge>
    <edge id=":229_2" function="internal">
        <lane id=":229_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.02" length="10.73" shape="854.35,126.39 856.64,128.85 858.91,130.13 861.16,130.22 863.40,129.12"/>
    </edge>
    <edge id=":229_3" function="internal">
        <lane id=":229_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.43" length="16.49" shape="854.35,126.39 856.73,130.67 856.76,134.01 854.43,136.41 849.75,137.86"/>
    </edge>
    <edge id=":229_4" function="internal">
        <lane id=":229_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.72" length="9.20" shape="849.22,134.70 851.83,133.89 853.13,132.56 853.12,130.69 851.79,128.30"/>
    </edge>
    <edge id=":229_5" function="internal">
        <lane id=":229_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="15.38" shape="849.22,134.70 852.96,133.91 856.67,132.74 860.20,131.15 863.40,129.12"/>
    </edge>
    <edge id=":233_0" function="internal">
        <lane id=":233_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.02" length="9.07" shape="819.09,294.74 817.85,292.47 816.25,291.35 814.31,291.38 812.00,292.56"/>
    </edge>
    <edge id=":233_1" function="internal">
        <lane id=":233_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.91" length="15.09" shape="819.09,294.74 818.14,290.52 818.75,287.18 820.95,284.74 824.73,283.17"/>
    </edge>
    <edge id=":233_2" function="internal">
        <lane id=":233_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.40" length="9.48" shape="825.49,286.28 823.17,287.26 821.83,288.80 821.47,290.92 822.09,293.61"/>
    </edge>
    <edge id=":233_3" function="internal">
        <lane id=":233_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="14.96" shape="825.49,286.28 821.91,287.36 818.46,288.78 815.15,290.53 812.00,292.56"/>
    </edge>
    <edge id=":233_4" function="internal">
        <lane id=":233_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="16.15" shape="810.15,289.95 813.47,287.84 817.15,285.92 820.97,284.33 824.73,283.17"/>
    </edge>
    <edge id=":233_5" function="internal">
        <lane id=":233_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.62" length="4.80" shape="810.15,289.95 814.03,287.96 814.47,287.95"/>
    </edge>
    <edge id=":233_6" function="internal">
        <lane id=":233_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.62" length="10.48" shape="814.47,287.95 817.31,287.91 820.00,289.79 822.09,293.61"/>
    </edge>
    <edge id=":236_0" function="internal">
        <lane id=":236_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.43" length="10.87" shape="817.69,471.67 815.56,470.18 813.46,470.18 811.39,471.68 809.35,474.67"/>
    </edge>
    <edge id=":236_1" function="internal">
        <lane id=":236_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="15.97" shape="817.69,471.67 814.81,469.40 811.37,468.04 807.38,467.57 802.82,468.01"/>
    </edge>
    <edge id=":236_2" function="internal">
        <lane id=":236_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="14.93" shape="817.69,471.67 815.03,468.22 813.72,464.82 813.75,461.46 815.12,458.16"/>
    </edge>
    <edge id=":236_3" function="internal">
        <lane id=":236_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.73" length="10.67" shape="817.84,459.85 816.93,462.12 816.99,464.48 818.02,466.92 820.00,469.45"/>
    </edge>
    <edge id=":236_4" function="internal">
        <lane id=":236_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="17.08" shape="817.84,459.85 809.35,474.67"/>
    </edge>
    <edge id=":236_5" function="internal">
        <lane id=":236_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="17.56" shape="817.84,459.85 815.47,462.65 812.18,464.94 807.96,466.73 802.82,468.01"/>
    </edge>
    <edge id=":236_6" function="internal">
        <lane id=":236_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="14.90" shape="802.24,464.86 806.73,463.77 810.37,462.29 813.17,460.42 815.12,458.16"/>
    </edge>
    <edge id=":236_7" function="internal">
        <lane id=":236_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="19.13" shape="802.24,464.86 807.61,464.37 812.37,464.97 816.50,466.66 820.00,469.45"/>
    </edge>
    <edge id=":236_8" function="internal">
        <lane id=":236_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.38" length="18.10" shape="802.24,464.86 807.87,464.53 810.92,466.05 811.42,469.43 809.35,474.67"/>
    </edge>
    <edge id=":236_9" function="internal">
        <lane id=":236_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.53" length="9.47" shape="806.54,473.14 807.62,470.40 807.36,468.63 805.76,467.83 802.82,468.01"/>
    </edge>
    <edge id=":236_10" function="internal">
        <lane id=":236_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="17.27" shape="806.54,473.14 815.12,458.16"/>
    </edge>
    <edge id=":236_11" function="internal">
        <lane id=":236_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.95" length="17.28" shape="806.54,473.14 809.69,468.67 812.98,466.56 816.42,466.82 820.00,469.45"/>
    </edge>
    <edge id=":242_0" function="internal">
        <lane id=":242_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="13.42" shape="893.61,602.30 892.26,599.39 890.05,597.37 886.98,596.22 883.04,595.96"/>
    </edge>
    <edge id=":242_1" function="internal">
        <lane id=":242_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="16.47" shape="893.61,602.30 892.71,598.86 892.09,595.40 891.86,591.32 892.15,586.02"/>
    </edge>
    <edge id=":242_2" function="internal">
        <lane id=":242_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.03" length="6.01" shape="893.61,602.30 893.22,597.95 893.95,596.48"/>
    </edge>
    <edge id=":242_12" function="internal">
        <lane id=":242_12_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.03" length="11.27" shape="893.95,596.48 894.77,594.85 898.27,593.00 903.71,592.40"/>
    </edge>
    <edge id=":242_3" function="internal">
        <lane id=":242_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.54" length="11.04" shape="903.70,595.60 900.03,595.95 897.64,597.04 896.53,598.88 896.70,601.45"/>
    </edge>
    <edge id=":242_4" function="internal">
        <lane id=":242_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="20.66" shape="903.70,595.60 883.04,595.96"/>
    </edge>
    <edge id=":242_5" function="internal">
        <lane id=":242_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="17.39" shape="903.70,595.60 898.30,594.98 894.57,593.18 892.52,590.19 892.15,586.02"/>
    </edge>
    <edge id=":242_6" function="internal">
        <lane id=":242_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.31" length="9.04" shape="898.52,586.65 898.64,589.15 899.54,590.95 901.23,592.03 903.71,592.40"/>
    </edge>
    <edge id=":242_7" function="internal">
        <lane id=":242_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="15.04" shape="898.52,586.65 897.74,591.41 896.84,595.02 896.32,598.15 896.70,601.45"/>
    </edge>
    <edge id=":242_8" function="internal">
        <lane id=":242_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="3.41" shape="895.34,586.33 894.44,589.62"/>
    </edge>
    <edge id=":242_13" function="internal">
        <lane id=":242_13_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="13.86" shape="894.44,589.62 894.23,590.37 891.81,593.32 888.08,595.18 883.04,595.96"/>
    </edge>
    <edge id=":242_9" function="internal">
        <lane id=":242_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.26" length="10.28" shape="882.91,592.77 885.31,592.24 887.12,590.89 888.34,588.71 888.97,585.71"/>
    </edge>
    <edge id=":242_10" function="internal">
        <lane id=":242_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="20.81" shape="882.91,592.77 903.71,592.40"/>
    </edge>
    <edge id=":242_11" function="internal">
        <lane id=":242_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="17.77" shape="882.91,592.77 888.00,593.13 891.99,594.70 894.89,597.48 896.70,601.45"/>
    </edge>
    <edge id=":244_0" function="internal">
        <lane id=":244_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="24.62" shape="762.12,840.65 761.12,835.51 759.26,828.71 757.16,821.96 755.48,816.97"/>
    </edge>
    <edge id=":244_1" function="internal">
        <lane id=":244_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="25.38" shape="762.12,840.65 762.04,835.29 762.37,827.98 762.88,820.67 763.37,815.31"/>
    </edge>
    <edge id=":244_2" function="internal">
        <lane id=":244_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.16" length="14.78" shape="762.12,840.65 762.35,836.76 763.87,833.85 766.68,831.93 770.77,830.99"/>
    </edge>
    <edge id=":244_3" function="internal">
        <lane id=":244_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.70" length="9.62" shape="771.08,834.18 768.36,834.78 766.49,836.02 765.47,837.87 765.31,840.35"/>
    </edge>
    <edge id=":244_4" function="internal">
        <lane id=":244_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="24.77" shape="771.08,834.18 766.68,833.42 762.62,830.31 758.88,824.82 755.48,816.97"/>
    </edge>
    <edge id=":244_5" function="internal">
        <lane id=":244_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="23.33" shape="771.08,834.18 766.91,833.35 764.23,829.93 763.05,823.91 763.37,815.31"/>
    </edge>
    <edge id=":244_6" function="internal">
        <lane id=":244_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.28" length="17.62" shape="766.55,815.65 766.17,822.57 766.75,827.44 768.28,830.24 770.77,830.99"/>
    </edge>
    <edge id=":244_7" function="internal">
        <lane id=":244_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="24.74" shape="766.55,815.65 766.06,820.91 765.55,828.00 765.23,835.09 765.31,840.35"/>
    </edge>
    <edge id=":244_8" function="internal">
        <lane id=":244_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.24" length="15.26" shape="766.55,815.65 764.83,819.28 761.55,820.81 758.00,820.09 755.48,816.97"/>
    </edge>
    <edge id=":244_9" function="internal">
        <lane id=":244_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.62" length="12.02" shape="758.49,815.89 760.19,819.73 761.56,820.91 762.62,819.44 763.37,815.31"/>
    </edge>
    <edge id=":244_10" function="internal">
        <lane id=":244_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="20.59" shape="758.49,815.89 761.37,822.73 764.38,827.53 767.51,830.28 770.77,830.99"/>
    </edge>
    <edge id=":244_11" function="internal">
        <lane id=":244_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="25.41" shape="758.49,815.89 760.20,821.00 762.36,828.02 764.28,835.09 765.31,840.35"/>
    </edge>
    <edge id=":246_0" function="internal">
        <lane id=":246_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.46" length="9.85" shape="791.75,741.77 790.29,738.96 788.81,738.01 787.33,738.94 785.83,741.74"/>
    </edge>
    <edge id=":246_1" function="internal">
        <lane id=":246_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="16.62" shape="791.75,741.77 789.54,737.20 786.92,733.84 783.89,731.68 780.46,730.73"/>
    </edge>
    <edge id=":246_2" function="internal">
        <lane id=":246_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="18.33" shape="791.75,741.77 790.13,735.94 790.33,731.51 792.37,728.48 796.23,726.85"/>
    </edge>
    <edge id=":246_3" function="internal">
        <lane id=":246_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.13" length="12.55" shape="796.85,729.99 794.54,731.08 793.42,733.21 793.48,736.39 794.73,740.61"/>
    </edge>
    <edge id=":246_4" function="internal">
        <lane id=":246_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="16.75" shape="796.85,729.99 793.60,731.22 790.68,733.59 788.09,737.10 785.83,741.74"/>
    </edge>
    <edge id=":246_5" function="internal">
        <lane id=":246_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="16.45" shape="796.85,729.99 792.92,730.58 788.68,730.90 784.43,730.95 780.46,730.73"/>
    </edge>
    <edge id=":246_6" function="internal">
        <lane id=":246_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="15.53" shape="780.77,727.54 784.59,727.77 788.53,727.73 792.45,727.43 796.23,726.85"/>
    </edge>
    <edge id=":246_7" function="internal">
        <lane id=":246_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="3.54" shape="780.77,727.54 784.19,728.45"/>
    </edge>
    <edge id=":246_8" function="internal">
        <lane id=":246_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.23" length="3.10" shape="780.77,727.54 783.73,728.43"/>
    </edge>
    <edge id=":246_12" function="internal">
        <lane id=":246_12_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="16.61" shape="784.19,728.45 785.10,728.69 788.87,731.25 792.08,735.22 794.73,740.61"/>
    </edge>
    <edge id=":246_13" function="internal">
        <lane id=":246_13_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.23" length="15.27" shape="783.73,728.43 784.97,728.80 787.22,731.59 787.51,735.90 785.83,741.74"/>
    </edge>
    <edge id=":246_9" function="internal">
        <lane id=":246_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.79" length="12.10" shape="782.86,740.54 784.11,736.47 784.12,733.47 782.91,731.56 780.46,730.73"/>
    </edge>
    <edge id=":246_10" function="internal">
        <lane id=":246_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="19.93" shape="782.86,740.54 785.51,735.18 788.62,731.11 792.20,728.33 796.23,726.85"/>
    </edge>
    <edge id=":246_11" function="internal">
        <lane id=":246_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.45" length="19.75" shape="782.86,740.54 785.86,734.93 788.84,733.07 791.80,734.97 794.73,740.61"/>
    </edge>
    <edge id=":25_0" function="internal">
        <lane id=":25_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="18.23" shape="118.66,578.47 112.86,579.98 108.33,581.42 104.88,583.21 102.33,585.75"/>
    </edge>
    <edge id=":25_1" function="internal">
        <lane id=":25_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.15" length="2.91" shape="117.85,575.37 114.96,575.66"/>
    </edge>
    <edge id=":25_6" function="internal">
        <lane id=":25_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.15" length="17.28" shape="114.96,575.66 112.33,575.91 108.87,574.14 107.50,570.05 108.20,563.65"/>
    </edge>
    <edge id=":25_2" function="internal">
        <lane id=":25_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.72" length="9.20" shape="111.32,564.37 111.07,567.10 111.81,568.81 113.54,569.50 116.25,569.18"/>
    </edge>
    <edge id=":25_3" function="internal">
        <lane id=":25_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="23.26" shape="111.32,564.37 109.85,569.19 107.49,575.36 104.80,581.37 102.33,585.75"/>
    </edge>
    <edge id=":25_4" function="internal">
        <lane id=":25_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="22.02" shape="99.72,583.90 102.10,579.70 104.62,574.08 106.81,568.30 108.20,563.65"/>
    </edge>
    <edge id=":25_5" function="internal">
        <lane id=":25_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="21.32" shape="99.72,583.90 102.28,580.72 105.84,577.50 110.67,574.57 117.05,572.28"/>
    </edge>
    <edge id=":251_0" function="internal">
        <lane id=":251_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.77" length="9.20" shape="832.77,842.34 831.02,840.28 829.26,839.61 827.51,840.32 825.76,842.41"/>
    </edge>
    <edge id=":251_1" function="internal">
        <lane id=":251_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="15.68" shape="832.77,842.34 830.29,839.23 827.31,836.87 823.83,835.27 819.85,834.42"/>
    </edge>
    <edge id=":251_2" function="internal">
        <lane id=":251_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="18.58" shape="832.77,842.34 830.58,838.63 828.25,834.23 826.09,829.74 824.40,825.78"/>
    </edge>
    <edge id=":251_3" function="internal">
        <lane id=":251_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="17.95" shape="827.38,824.62 829.03,828.50 831.09,832.79 833.32,837.00 835.47,840.62"/>
    </edge>
    <edge id=":251_4" function="internal">
        <lane id=":251_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="18.55" shape="827.38,824.62 828.65,829.26 828.80,833.77 827.84,838.15 825.76,842.41"/>
    </edge>
    <edge id=":251_5" function="internal">
        <lane id=":251_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.43" length="16.51" shape="827.38,824.62 828.53,829.40 827.66,832.63 824.76,834.30 819.85,834.42"/>
    </edge>
    <edge id=":251_6" function="internal">
        <lane id=":251_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.72" length="9.20" shape="820.20,831.24 822.94,831.17 824.55,830.24 825.04,828.44 824.40,825.78"/>
    </edge>
    <edge id=":251_7" function="internal">
        <lane id=":251_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="18.54" shape="820.20,831.24 824.90,832.24 829.01,834.14 832.53,836.93 835.47,840.62"/>
    </edge>
    <edge id=":251_8" function="internal">
        <lane id=":251_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.47" length="16.44" shape="820.20,831.24 824.96,832.43 827.47,834.68 827.74,838.01 825.76,842.41"/>
    </edge>
    <edge id=":251_9" function="internal">
        <lane id=":251_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.78" length="9.30" shape="823.05,840.71 824.16,838.23 823.99,836.36 822.56,835.09 819.85,834.42"/>
    </edge>
    <edge id=":251_10" function="internal">
        <lane id=":251_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="15.56" shape="823.05,840.71 824.79,837.14 825.60,833.46 825.46,829.68 824.40,825.78"/>
    </edge>
    <edge id=":251_11" function="internal">
        <lane id=":251_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.46" length="16.30" shape="823.05,840.71 826.15,837.01 829.25,835.76 832.36,836.97 835.47,840.62"/>
    </edge>
    <edge id=":254_0" function="internal">
        <lane id=":254_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="15.26" shape="785.57,925.44 781.28,924.91 778.28,924.62 775.36,924.95 771.31,926.24"/>
        <lane id=":254_0_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="15.26" shape="785.89,922.25 781.17,921.68 777.86,921.41 774.64,921.81 770.18,923.25"/>
    </edge>
    <edge id=":254_2" function="internal">
        <lane id=":254_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="5.40" shape="785.89,922.25 780.65,920.94"/>
    </edge>
    <edge id=":254_3" function="internal">
        <lane id=":254_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.16" length="5.05" shape="785.89,922.25 781.01,920.97"/>
    </edge>
    <edge id=":254_14" function="internal">
        <lane id=":254_14_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="16.50" shape="780.65,920.94 780.54,920.91 776.35,918.08 773.34,913.77 771.50,907.98"/>
    </edge>
    <edge id=":254_15" function="internal">
        <lane id=":254_15_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.16" length="14.97" shape="781.01,920.97 780.60,920.86 777.98,918.01 778.04,913.71 780.78,907.95"/>
    </edge>
    <edge id=":254_4" function="internal">
        <lane id=":254_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.74" length="9.18" shape="783.49,909.65 782.37,912.13 782.50,914.00 783.89,915.25 786.53,915.89"/>
    </edge>
    <edge id=":254_5" function="internal">
        <lane id=":254_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="19.52" shape="783.49,909.65 781.54,913.09 779.17,916.78 775.64,920.30 770.18,923.25"/>
    </edge>
    <edge id=":254_6" function="internal">
        <lane id=":254_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.51" length="20.16" shape="783.49,909.65 779.39,914.88 776.03,916.34 773.40,914.04 771.50,907.98"/>
    </edge>
    <edge id=":254_7" function="internal">
        <lane id=":254_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.55" length="10.23" shape="774.65,907.38 775.60,910.38 776.94,911.48 778.67,910.67 780.78,907.95"/>
    </edge>
    <edge id=":254_8" function="internal">
        <lane id=":254_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="17.77" shape="774.65,907.38 776.14,912.13 778.57,915.67 781.92,917.98 786.21,919.07"/>
    </edge>
    <edge id=":254_9" function="internal">
        <lane id=":254_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="17.89" shape="774.65,907.38 775.32,913.33 774.80,917.96 773.09,921.26 770.18,923.25"/>
    </edge>
    <edge id=":254_10" function="internal">
        <lane id=":254_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.56" length="10.90" shape="767.92,917.26 770.02,915.97 771.32,913.99 771.81,911.33 771.50,907.98"/>
    </edge>
    <edge id=":254_11" function="internal">
        <lane id=":254_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="16.21" shape="767.92,917.26 772.69,915.22 776.14,913.14 778.69,910.80 780.78,907.95"/>
    </edge>
    <edge id=":254_12" function="internal">
        <lane id=":254_12_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="18.23" shape="767.92,917.26 773.21,915.52 777.02,914.98 780.94,915.24 786.53,915.89"/>
        <lane id=":254_12_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="18.23" shape="769.05,920.25 773.92,918.66 777.44,918.20 781.05,918.46 786.21,919.07"/>
    </edge>
    <edge id=":259_0" function="internal">
        <lane id=":259_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="17.09" shape="838.40,1060.82 834.35,1061.38 829.87,1061.56 825.42,1061.28 821.45,1060.45"/>
    </edge>
    <edge id=":259_1" function="internal">
        <lane id=":259_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.40" length="16.81" shape="838.40,1060.82 833.36,1061.13 830.33,1059.68 829.32,1056.48 830.32,1051.53"/>
    </edge>
    <edge id=":259_2" function="internal">
        <lane id=":259_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.67" length="9.24" shape="833.35,1052.57 832.80,1055.29 833.35,1057.05 835.02,1057.85 837.79,1057.68"/>
    </edge>
    <edge id=":259_3" function="internal">
        <lane id=":259_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="16.12" shape="833.35,1052.57 831.24,1057.00 828.56,1059.79 825.29,1060.94 821.45,1060.45"/>
    </edge>
    <edge id=":259_4" function="internal">
        <lane id=":259_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.20" length="11.07" shape="822.42,1057.40 824.90,1057.66 827.04,1056.77 828.85,1054.73 830.32,1051.53"/>
    </edge>
    <edge id=":259_5" function="internal">
        <lane id=":259_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="15.52" shape="822.42,1057.40 826.14,1058.22 830.05,1058.47 833.99,1058.25 837.79,1057.68"/>
    </edge>
    <edge id=":26_0" function="internal">
        <lane id=":26_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="22.81" shape="20.39,711.68 18.82,707.10 18.97,702.04 20.84,696.48 24.43,690.42"/>
    </edge>
    <edge id=":26_1" function="internal">
        <lane id=":26_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.18" length="19.73" shape="23.18,710.11 21.34,705.10 22.16,701.34 25.64,698.84 31.77,697.58"/>
    </edge>
    <edge id=":26_2" function="internal">
        <lane id=":26_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.78" length="9.16" shape="32.04,700.77 29.41,701.36 27.99,702.59 27.77,704.46 28.76,706.97"/>
    </edge>
    <edge id=":26_3" function="internal">
        <lane id=":26_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.58" length="19.37" shape="32.04,700.77 25.61,700.63 22.20,698.85 21.81,695.45 24.43,690.42"/>
    </edge>
    <edge id=":26_4" function="internal">
        <lane id=":26_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.78" length="10.60" shape="27.05,692.27 25.73,694.88 26.08,696.63 28.09,697.53 31.77,697.58"/>
    </edge>
    <edge id=":26_5" function="internal">
        <lane id=":26_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="17.28" shape="27.05,692.27 24.84,696.31 23.93,700.37 24.31,704.44 25.97,708.54"/>
    </edge>
    <edge id=":263_0" function="internal">
        <lane id=":263_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.90" length="11.32" shape="928.53,94.43 926.37,91.37 924.17,89.70 921.91,89.39 919.62,90.47"/>
    </edge>
    <edge id=":263_1" function="internal">
        <lane id=":263_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="17.99" shape="928.53,94.43 925.54,89.36 922.85,85.53 920.08,82.88 916.83,81.34"/>
    </edge>
    <edge id=":263_2" function="internal">
        <lane id=":263_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.16" length="20.12" shape="931.31,92.84 929.35,87.68 930.15,83.88 933.71,81.46 940.03,80.41"/>
    </edge>
    <edge id=":263_3" function="internal">
        <lane id=":263_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.73" length="9.19" shape="940.19,83.60 937.50,84.10 936.06,85.28 935.84,87.13 936.87,89.66"/>
    </edge>
    <edge id=":263_4" function="internal">
        <lane id=":263_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="21.84" shape="940.19,83.60 935.43,84.35 929.52,85.99 923.81,88.15 919.62,90.47"/>
    </edge>
    <edge id=":263_5" function="internal">
        <lane id=":263_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="23.51" shape="940.19,83.60 935.11,83.54 928.44,83.07 921.81,82.30 916.83,81.34"/>
    </edge>
    <edge id=":263_6" function="internal">
        <lane id=":263_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="22.48" shape="917.70,78.26 922.52,79.20 928.80,79.93 935.11,80.36 940.03,80.41"/>
    </edge>
    <edge id=":263_7" function="internal">
        <lane id=":263_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="21.46" shape="917.70,78.26 921.59,79.64 925.84,82.01 930.11,85.75 934.09,91.25"/>
    </edge>
    <edge id=":263_8" function="internal">
        <lane id=":263_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.43" length="18.09" shape="917.70,78.26 922.75,80.41 924.75,83.16 923.71,86.51 919.62,90.47"/>
    </edge>
    <edge id=":263_9" function="internal">
        <lane id=":263_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.63" length="9.70" shape="917.68,87.92 919.92,85.77 920.52,83.96 919.49,82.48 916.83,81.34"/>
    </edge>
    <edge id=":263_10" function="internal">
        <lane id=":263_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="23.73" shape="917.68,87.92 922.15,85.50 928.48,83.12 934.99,81.26 940.03,80.41"/>
    </edge>
    <edge id=":263_11" function="internal">
        <lane id=":263_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="19.71" shape="917.68,87.92 922.50,85.25 926.84,84.91 930.70,86.91 934.09,91.25"/>
    </edge>
    <edge id=":266_0" function="internal">
        <lane id=":266_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.58" length="7.33" shape="860.04,399.85 858.12,399.56 856.42,399.86 854.96,400.77 853.72,402.27"/>
    </edge>
    <edge id=":266_1" function="internal">
        <lane id=":266_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="10.97" shape="860.04,399.85 857.28,398.74 855.08,397.18 853.43,395.17 852.33,392.71"/>
    </edge>
    <edge id=":266_2" function="internal">
        <lane id=":266_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.96" length="7.80" shape="855.39,391.77 856.16,393.48 857.34,394.89 858.94,395.99 860.94,396.78"/>
    </edge>
    <edge id=":266_3" function="internal">
        <lane id=":266_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="10.96" shape="855.39,391.77 855.88,394.39 855.77,397.02 855.05,399.64 853.72,402.27"/>
    </edge>
    <edge id=":266_4" function="internal">
        <lane id=":266_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="8.22" shape="851.01,400.57 852.03,398.58 852.59,396.60 852.69,394.65 852.33,392.71"/>
    </edge>
    <edge id=":266_5" function="internal">
        <lane id=":266_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.10" length="11.52" shape="851.01,400.57 852.95,398.22 855.25,396.80 857.91,396.32 860.94,396.78"/>
    </edge>
    <edge id=":269_0" function="internal">
        <lane id=":269_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="14.94" shape="940.38,260.77 936.63,260.68 932.89,260.70 929.18,260.98 925.51,261.64"/>
    </edge>
    <edge id=":269_1" function="internal">
        <lane id=":269_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.38" length="17.71" shape="940.38,260.77 934.99,259.93 932.33,257.82 932.41,254.42 935.22,249.75"/>
    </edge>
    <edge id=":269_2" function="internal">
        <lane id=":269_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.56" length="9.39" shape="937.73,251.72 936.24,254.20 936.20,256.01 937.61,257.13 940.47,257.57"/>
    </edge>
    <edge id=":269_3" function="internal">
        <lane id=":269_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="15.99" shape="937.73,251.72 935.20,254.76 932.28,257.71 929.03,260.14 925.51,261.64"/>
    </edge>
    <edge id=":269_4" function="internal">
        <lane id=":269_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="13.95" shape="924.74,258.54 927.99,257.21 930.64,255.17 932.96,252.61 935.22,249.75"/>
    </edge>
    <edge id=":269_5" function="internal">
        <lane id=":269_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="15.80" shape="924.74,258.54 928.55,257.86 932.55,257.55 936.59,257.49 940.47,257.57"/>
    </edge>
    <edge id=":272_0" function="internal">
        <lane id=":272_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.02" length="9.98" shape="975.32,420.41 973.51,418.44 971.63,417.95 969.68,418.93 967.65,421.38"/>
    </edge>
    <edge id=":272_1" function="internal">
        <lane id=":272_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="15.73" shape="975.32,420.41 972.82,417.48 969.73,415.43 966.04,414.23 961.76,413.91"/>
    </edge>
    <edge id=":272_2" function="internal">
        <lane id=":272_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="16.30" shape="975.32,420.41 973.38,416.94 971.81,413.03 970.80,408.96 970.57,405.04"/>
    </edge>
    <edge id=":272_3" function="internal">
        <lane id=":272_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="14.32" shape="973.76,405.23 973.92,408.84 974.74,412.24 976.14,415.49 977.99,418.65"/>
    </edge>
    <edge id=":272_4" function="internal">
        <lane id=":272_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="17.42" shape="973.76,405.23 973.07,409.27 971.62,413.60 969.71,417.79 967.65,421.38"/>
    </edge>
    <edge id=":272_5" function="internal">
        <lane id=":272_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="16.51" shape="973.76,405.23 972.83,408.93 970.52,411.61 966.83,413.27 961.76,413.91"/>
    </edge>
    <edge id=":272_6" function="internal">
        <lane id=":272_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.52" length="11.67" shape="961.69,410.71 965.46,410.28 968.19,409.19 969.89,407.45 970.57,405.04"/>
    </edge>
    <edge id=":272_7" function="internal">
        <lane id=":272_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="18.97" shape="961.69,410.71 966.81,411.11 971.23,412.57 974.96,415.08 977.99,418.65"/>
    </edge>
    <edge id=":272_8" function="internal">
        <lane id=":272_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.38" length="17.37" shape="961.69,410.71 966.96,411.26 969.71,413.23 969.94,416.60 967.65,421.38"/>
    </edge>
    <edge id=":272_9" function="internal">
        <lane id=":272_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.60" length="9.33" shape="964.96,419.64 966.19,417.07 966.07,415.26 964.59,414.21 961.76,413.91"/>
    </edge>
    <edge id=":272_10" function="internal">
        <lane id=":272_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="15.79" shape="964.96,419.64 966.95,416.29 968.68,412.64 969.95,408.84 970.57,405.04"/>
    </edge>
    <edge id=":272_11" function="internal">
        <lane id=":272_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.64" length="16.93" shape="964.96,419.64 968.33,415.65 971.62,414.15 974.84,415.15 977.99,418.65"/>
    </edge>
    <edge id=":275_0" function="internal">
        <lane id=":275_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.83" length="9.13" shape="910.03,530.01 907.53,529.10 905.65,529.35 904.39,530.78 903.77,533.37"/>
    </edge>
    <edge id=":275_1" function="internal">
        <lane id=":275_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="21.77" shape="910.03,530.01 905.75,527.84 900.27,525.20 894.75,522.65 890.33,520.76"/>
    </edge>
    <edge id=":275_2" function="internal">
        <lane id=":275_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="18.44" shape="910.03,530.01 904.95,526.66 902.03,523.15 901.28,519.50 902.71,515.70"/>
    </edge>
    <edge id=":275_3" function="internal">
        <lane id=":275_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.47" length="13.03" shape="905.39,517.44 904.61,519.85 905.37,522.29 907.68,524.73 911.54,527.19"/>
    </edge>
    <edge id=":275_4" function="internal">
        <lane id=":275_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="16.37" shape="905.39,517.44 904.10,520.58 903.86,523.99 903.97,528.11 903.77,533.37"/>
        <lane id=":275_4_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="16.37" shape="905.39,517.44 903.61,520.50 902.27,523.77 901.29,527.78 900.58,533.06"/>
    </edge>
    <edge id=":275_6" function="internal">
        <lane id=":275_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="16.88" shape="905.39,517.44 902.66,520.41 899.24,521.96 895.13,522.08 890.33,520.76"/>
    </edge>
    <edge id=":275_7" function="internal">
        <lane id=":275_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.13" length="12.45" shape="891.50,517.79 895.15,518.82 898.23,518.81 900.75,517.77 902.71,515.70"/>
    </edge>
    <edge id=":275_8" function="internal">
        <lane id=":275_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="22.14" shape="891.50,517.79 895.98,519.70 901.61,522.30 907.20,524.99 911.54,527.19"/>
    </edge>
    <edge id=":275_9" function="internal">
        <lane id=":275_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="19.25" shape="891.50,517.79 895.89,520.25 898.87,523.61 900.43,527.88 900.58,533.06"/>
    </edge>
    <edge id=":275_10" function="internal">
        <lane id=":275_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="13.14" shape="894.21,532.43 894.33,528.04 893.72,524.64 892.39,522.21 890.33,520.76"/>
    </edge>
    <edge id=":275_11" function="internal">
        <lane id=":275_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="19.09" shape="894.21,532.43 895.55,526.47 897.79,522.14 900.36,518.77 902.71,515.70"/>
    </edge>
    <edge id=":275_12" function="internal">
        <lane id=":275_12_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.20" length="19.42" shape="897.40,532.74 898.74,527.74 901.54,525.14 905.81,524.96 911.54,527.19"/>
    </edge>
    <edge id=":279_0" function="internal">
        <lane id=":279_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="19.18" shape="997.65,598.10 993.34,597.26 988.20,596.59 983.02,596.15 978.62,595.98"/>
    </edge>
    <edge id=":279_1" function="internal">
        <lane id=":279_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="19.92" shape="997.65,598.10 993.51,596.40 988.86,593.57 984.50,590.26 981.24,587.12"/>
    </edge>
    <edge id=":279_2" function="internal">
        <lane id=":279_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.51" length="6.14" shape="997.65,598.10 993.40,596.36 992.40,595.19"/>
    </edge>
    <edge id=":279_12" function="internal">
        <lane id=":279_12_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.51" length="9.67" shape="992.40,595.19 991.26,593.84 991.23,590.53 993.32,586.44"/>
    </edge>
    <edge id=":279_3" function="internal">
        <lane id=":279_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.86" length="9.12" shape="995.94,588.27 994.74,590.63 994.75,592.54 995.99,594.00 998.44,595.00"/>
    </edge>
    <edge id=":279_4" function="internal">
        <lane id=":279_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="19.72" shape="995.94,588.27 992.82,591.67 988.89,594.08 984.16,595.52 978.62,595.98"/>
    </edge>
    <edge id=":279_5" function="internal">
        <lane id=":279_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.22" length="17.88" shape="995.94,588.27 992.72,591.49 989.20,592.36 985.37,590.91 981.24,587.12"/>
    </edge>
    <edge id=":279_6" function="internal">
        <lane id=":279_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.78" length="11.75" shape="983.66,585.03 986.47,587.67 989.02,588.78 991.30,588.37 993.32,586.44"/>
    </edge>
    <edge id=":279_7" function="internal">
        <lane id=":279_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="18.02" shape="983.66,585.03 986.67,588.01 990.46,590.97 994.55,593.46 998.44,595.00"/>
    </edge>
    <edge id=":279_8" function="internal">
        <lane id=":279_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.39" length="3.38" shape="983.66,585.03 985.56,587.83"/>
    </edge>
    <edge id=":279_13" function="internal">
        <lane id=":279_13_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.39" length="15.12" shape="985.56,587.83 986.92,589.85 987.16,593.28 984.40,595.32 978.62,595.98"/>
    </edge>
    <edge id=":279_9" function="internal">
        <lane id=":279_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.51" length="9.56" shape="978.64,592.78 981.62,592.44 983.05,591.38 982.92,589.61 981.24,587.12"/>
    </edge>
    <edge id=":279_10" function="internal">
        <lane id=":279_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="16.64" shape="978.64,592.78 983.38,592.40 987.41,591.22 990.72,589.23 993.32,586.44"/>
    </edge>
    <edge id=":279_11" function="internal">
        <lane id=":279_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="19.96" shape="978.64,592.78 983.16,592.96 988.60,593.44 994.00,594.14 998.44,595.00"/>
    </edge>
    <edge id=":281_0" function="internal">
        <lane id=":281_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.62" length="11.94" shape="924.23,713.62 922.85,710.15 921.03,707.83 918.77,706.67 916.06,706.66"/>
    </edge>
    <edge id=":281_1" function="internal">
        <lane id=":281_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="17.36" shape="924.23,713.62 919.55,696.90"/>
    </edge>
    <edge id=":281_2" function="internal">
        <lane id=":281_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.39" length="17.20" shape="924.23,713.62 923.46,708.45 924.66,705.30 927.84,704.17 932.99,705.06"/>
    </edge>
    <edge id=":281_3" function="internal">
        <lane id=":281_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.62" length="9.30" shape="932.05,708.11 929.26,707.63 927.54,708.25 926.89,709.95 927.31,712.75"/>
    </edge>
    <edge id=":281_4" function="internal">
        <lane id=":281_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="16.19" shape="932.05,708.11 928.22,707.13 924.10,706.47 919.96,706.27 916.06,706.66"/>
    </edge>
    <edge id=":281_5" function="internal">
        <lane id=":281_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="17.25" shape="932.05,708.11 928.08,706.26 924.28,703.42 921.24,700.12 919.55,696.90"/>
    </edge>
    <edge id=":281_6" function="internal">
        <lane id=":281_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="14.32" shape="922.63,696.05 923.93,698.99 926.09,701.47 929.11,703.49 932.99,705.06"/>
    </edge>
    <edge id=":281_7" function="internal">
        <lane id=":281_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="17.33" shape="922.63,696.05 927.31,712.75"/>
    </edge>
    <edge id=":281_8" function="internal">
        <lane id=":281_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.87" length="14.48" shape="922.63,696.05 923.13,700.03 922.20,703.13 919.84,705.34 916.06,706.66"/>
    </edge>
    <edge id=":281_9" function="internal">
        <lane id=":281_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.35" length="9.04" shape="915.44,703.52 917.81,702.69 919.28,701.32 919.86,699.38 919.55,696.90"/>
    </edge>
    <edge id=":281_10" function="internal">
        <lane id=":281_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="17.74" shape="915.44,703.52 919.58,703.15 924.27,703.37 928.93,704.06 932.99,705.06"/>
    </edge>
    <edge id=":281_11" function="internal">
        <lane id=":281_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="1.74" shape="915.44,703.52 917.17,703.72"/>
    </edge>
    <edge id=":281_12" function="internal">
        <lane id=":281_12_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="14.28" shape="917.17,703.72 918.95,703.92 922.50,706.01 925.49,709.15 927.31,712.75"/>
    </edge>
    <edge id=":286_0" function="internal">
        <lane id=":286_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="23.66" shape="871.86,917.31 872.73,922.33 873.06,929.08 872.79,935.82 871.90,940.81"/>
    </edge>
    <edge id=":286_1" function="internal">
        <lane id=":286_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.19" length="19.57" shape="871.86,917.31 873.03,923.40 872.06,927.57 868.96,929.82 863.71,930.14"/>
    </edge>
    <edge id=":286_2" function="internal">
        <lane id=":286_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.80" length="9.14" shape="864.35,923.77 867.03,923.67 868.67,922.72 869.26,920.93 868.81,918.28"/>
    </edge>
    <edge id=":286_3" function="internal">
        <lane id=":286_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="19.31" shape="864.03,926.95 869.11,928.28 872.11,931.04 873.04,935.21 871.90,940.81"/>
    </edge>
    <edge id=":286_4" function="internal">
        <lane id=":286_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.39" length="10.21" shape="868.87,939.77 869.27,937.23 868.48,935.31 866.52,934.01 863.39,933.32"/>
    </edge>
    <edge id=":286_5" function="internal">
        <lane id=":286_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="21.66" shape="868.87,939.77 869.76,935.09 870.02,929.04 869.69,922.99 868.81,918.28"/>
    </edge>
    <edge id=":29_0" function="internal">
        <lane id=":29_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="21.60" shape="211.43,557.27 207.53,556.55 202.74,556.98 197.01,558.22 190.27,559.96"/>
    </edge>
    <edge id=":29_1" function="internal">
        <lane id=":29_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="25.85" shape="211.43,557.27 206.54,554.89 200.00,551.26 193.56,547.45 188.97,544.52"/>
    </edge>
    <edge id=":29_2" function="internal">
        <lane id=":29_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="3.24" shape="211.43,557.27 208.58,555.73"/>
    </edge>
    <edge id=":29_12" function="internal">
        <lane id=":29_12_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="13.75" shape="208.58,555.73 206.75,554.75 204.03,551.77 203.28,548.31 204.49,544.39"/>
    </edge>
    <edge id=":29_3" function="internal">
        <lane id=":29_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.01" length="11.47" shape="207.32,545.88 206.63,548.35 207.28,550.58 209.28,552.56 212.63,554.30"/>
    </edge>
    <edge id=":29_4" function="internal">
        <lane id=":29_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="21.51" shape="207.32,545.88 204.75,549.33 200.91,552.31 195.82,554.82 189.47,556.86"/>
    </edge>
    <edge id=":29_5" function="internal">
        <lane id=":29_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="20.98" shape="207.32,545.88 204.52,548.93 200.53,549.71 195.35,548.24 188.97,544.52"/>
    </edge>
    <edge id=":29_6" function="internal">
        <lane id=":29_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.99" length="15.50" shape="190.79,541.89 195.77,544.91 199.71,546.34 202.61,546.16 204.49,544.39"/>
    </edge>
    <edge id=":29_7" function="internal">
        <lane id=":29_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="25.14" shape="190.79,541.89 195.29,544.77 201.51,548.47 207.84,551.97 212.63,554.30"/>
    </edge>
    <edge id=":29_8" function="internal">
        <lane id=":29_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.17" length="22.88" shape="190.79,541.89 196.46,546.83 198.13,550.97 195.80,554.31 189.47,556.86"/>
    </edge>
    <edge id=":29_9" function="internal">
        <lane id=":29_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.51" length="9.54" shape="187.86,550.67 190.65,549.58 191.76,548.19 191.20,546.51 188.97,544.52"/>
    </edge>
    <edge id=":29_10" function="internal">
        <lane id=":29_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="17.92" shape="187.86,550.67 194.68,548.78 199.73,547.11 202.99,545.64 204.49,544.39"/>
    </edge>
    <edge id=":29_11" function="internal">
        <lane id=":29_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="24.28" shape="188.66,553.76 195.84,552.53 202.54,552.39 208.29,553.08 212.63,554.30"/>
    </edge>
    <edge id=":291_0" function="internal">
        <lane id=":291_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="14.99" shape="998.09,1029.54 983.40,1032.52"/>
    </edge>
    <edge id=":291_1" function="internal">
        <lane id=":291_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.48" length="16.00" shape="998.09,1029.54 993.42,1029.85 990.39,1028.50 989.00,1025.49 989.24,1020.82"/>
    </edge>
    <edge id=":291_2" function="internal">
        <lane id=":291_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.82" length="9.14" shape="992.38,1021.43 992.24,1024.09 993.04,1025.82 994.77,1026.59 997.44,1026.41"/>
    </edge>
    <edge id=":291_3" function="internal">
        <lane id=":291_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="15.19" shape="992.38,1021.43 991.12,1025.76 989.20,1029.05 986.63,1031.31 983.40,1032.52"/>
    </edge>
    <edge id=":291_4" function="internal">
        <lane id=":291_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="11.38" shape="982.79,1029.38 985.06,1028.48 986.89,1026.75 988.29,1024.20 989.24,1020.82"/>
    </edge>
    <edge id=":291_5" function="internal">
        <lane id=":291_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="14.95" shape="982.79,1029.38 997.44,1026.41"/>
    </edge>
    <edge id=":293_0" function="internal">
        <lane id=":293_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.66" length="9.38" shape="996.71,186.16 995.42,183.66 993.88,182.67 992.09,183.18 990.04,185.20"/>
    </edge>
    <edge id=":293_1" function="internal">
        <lane id=":293_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="15.16" shape="996.71,186.16 995.60,182.89 994.42,179.87 992.63,176.68 989.65,172.91"/>
    </edge>
    <edge id=":293_2" function="internal">
        <lane id=":293_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.51" length="17.53" shape="996.71,186.16 995.66,181.12 996.77,177.90 1000.03,176.49 1005.45,176.91"/>
    </edge>
    <edge id=":293_3" function="internal">
        <lane id=":293_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.80" length="9.85" shape="1004.81,180.04 1001.71,179.79 999.82,180.55 999.16,182.31 999.72,185.08"/>
    </edge>
    <edge id=":293_4" function="internal">
        <lane id=":293_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="16.53" shape="1004.81,180.04 1000.42,179.66 996.50,180.39 993.03,182.24 990.04,185.20"/>
    </edge>
    <edge id=":293_5" function="internal">
        <lane id=":293_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="17.18" shape="1004.81,180.04 1001.16,179.39 997.49,178.44 993.68,176.52 989.65,172.91"/>
    </edge>
    <edge id=":293_6" function="internal">
        <lane id=":293_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="14.09" shape="994.42,168.64 997.39,171.96 999.82,174.33 1002.30,175.92 1005.45,176.91"/>
    </edge>
    <edge id=":293_7" function="internal">
        <lane id=":293_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="17.59" shape="994.42,168.64 997.44,173.26 998.60,177.51 998.99,181.43 999.72,185.08"/>
    </edge>
    <edge id=":293_8" function="internal">
        <lane id=":293_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="2.35" shape="992.03,170.77 993.22,172.80"/>
    </edge>
    <edge id=":293_12" function="internal">
        <lane id=":293_12_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="13.57" shape="993.22,172.80 993.77,173.76 994.02,177.16 992.78,180.97 990.04,185.20"/>
    </edge>
    <edge id=":293_9" function="internal">
        <lane id=":293_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.94" length="9.02" shape="987.52,183.22 988.74,181.13 989.11,179.08 988.61,177.04 987.26,175.04"/>
    </edge>
    <edge id=":293_10" function="internal">
        <lane id=":293_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="20.08" shape="987.52,183.22 991.17,179.61 995.38,177.35 1000.14,176.45 1005.45,176.91"/>
    </edge>
    <edge id=":293_11" function="internal">
        <lane id=":293_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.41" length="17.18" shape="987.52,183.22 991.26,179.55 994.54,178.64 997.36,180.48 999.72,185.08"/>
    </edge>
    <edge id=":296_0" function="internal">
        <lane id=":296_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.20" length="11.29" shape="1056.77,52.68 1060.04,51.80 1062.23,52.34 1063.35,54.30 1063.39,57.68"/>
    </edge>
    <edge id=":296_1" function="internal">
        <lane id=":296_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.97" length="3.76" shape="1060.21,57.30 1060.20,56.17 1059.83,55.52 1059.09,55.34 1058.01,55.63"/>
    </edge>
    <edge id=":300_0" function="internal">
        <lane id=":300_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="23.20" shape="1075.63,183.54 1077.09,189.90 1076.93,195.62 1075.14,200.68 1071.72,205.10"/>
    </edge>
    <edge id=":300_1" function="internal">
        <lane id=":300_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.02" length="20.00" shape="1075.63,183.54 1076.35,188.45 1074.52,191.48 1070.14,192.64 1063.21,191.91"/>
    </edge>
    <edge id=":300_2" function="internal">
        <lane id=":300_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.47" length="12.52" shape="1063.84,188.77 1068.49,189.34 1071.50,188.83 1072.87,187.24 1072.60,184.57"/>
    </edge>
    <edge id=":300_3" function="internal">
        <lane id=":300_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.13" length="21.45" shape="1063.84,188.77 1070.44,190.92 1073.58,193.97 1073.27,197.93 1069.50,202.80"/>
    </edge>
    <edge id=":300_4" function="internal">
        <lane id=":300_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.59" length="9.34" shape="1065.05,198.21 1066.83,195.98 1067.11,194.18 1065.91,192.83 1063.21,191.91"/>
    </edge>
    <edge id=":300_5" function="internal">
        <lane id=":300_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="17.77" shape="1067.27,200.50 1070.64,196.57 1072.65,192.61 1073.30,188.61 1072.60,184.57"/>
    </edge>
    <edge id=":302_0" function="internal">
        <lane id=":302_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="27.10" shape="1021.62,253.61 1016.02,259.02 1010.55,264.48 1006.07,269.49 1003.42,273.58"/>
    </edge>
    <edge id=":302_1" function="internal">
        <lane id=":302_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="5.78" shape="1019.39,251.31 1015.02,255.10"/>
    </edge>
    <edge id=":302_2" function="internal">
        <lane id=":302_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.43" length="2.20" shape="1019.39,251.31 1017.45,252.35"/>
    </edge>
    <edge id=":302_12" function="internal">
        <lane id=":302_12_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="18.69" shape="1015.02,255.10 1013.65,256.29 1008.21,259.81 1003.07,261.86 998.24,262.46"/>
    </edge>
    <edge id=":302_13" function="internal">
        <lane id=":302_13_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.43" length="17.54" shape="1017.45,252.35 1014.79,253.76 1010.48,252.94 1007.39,249.48 1006.40,244.06"/>
    </edge>
    <edge id=":302_3" function="internal">
        <lane id=":302_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.46" length="9.89" shape="1009.60,244.26 1009.75,247.45 1010.69,248.92 1012.42,248.68 1014.94,246.71"/>
    </edge>
    <edge id=":302_4" function="internal">
        <lane id=":302_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="30.00" shape="1009.60,244.26 1008.78,250.30 1007.13,259.06 1005.16,267.76 1003.42,273.58"/>
    </edge>
    <edge id=":302_5" function="internal">
        <lane id=":302_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="23.77" shape="1009.60,244.26 1008.47,252.33 1006.20,258.06 1002.79,261.43 998.24,262.46"/>
    </edge>
    <edge id=":302_6" function="internal">
        <lane id=":302_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="18.83" shape="998.33,259.26 1001.51,258.39 1003.92,255.56 1005.55,250.79 1006.40,244.06"/>
    </edge>
    <edge id=":302_7" function="internal">
        <lane id=":302_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="21.93" shape="998.33,259.26 1002.51,258.70 1007.05,256.81 1011.93,253.58 1017.16,249.01"/>
    </edge>
    <edge id=":302_8" function="internal">
        <lane id=":302_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.16" length="19.02" shape="998.33,259.26 1002.79,260.27 1005.12,263.00 1005.33,267.43 1003.42,273.58"/>
    </edge>
    <edge id=":302_9" function="internal">
        <lane id=":302_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.70" length="12.38" shape="1000.47,272.33 1001.87,268.08 1001.97,265.02 1000.76,263.14 998.24,262.46"/>
    </edge>
    <edge id=":302_10" function="internal">
        <lane id=":302_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="28.92" shape="1000.47,272.33 1002.18,266.67 1004.06,258.34 1005.62,249.94 1006.40,244.06"/>
    </edge>
    <edge id=":302_11" function="internal">
        <lane id=":302_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="28.78" shape="1000.47,272.33 1002.89,267.72 1006.86,261.55 1011.80,254.94 1017.16,249.01"/>
    </edge>
    <edge id=":309_0" function="internal">
        <lane id=":309_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.64" length="9.27" shape="1056.33,512.36 1054.89,509.95 1053.31,509.03 1051.57,509.60 1049.67,511.67"/>
    </edge>
    <edge id=":309_1" function="internal">
        <lane id=":309_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="17.35" shape="1056.33,512.36 1054.45,508.70 1051.94,504.88 1049.07,501.34 1046.11,498.49"/>
    </edge>
    <edge id=":309_2" function="internal">
        <lane id=":309_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="3.73" shape="1056.33,512.36 1055.25,508.79"/>
    </edge>
    <edge id=":309_12" function="internal">
        <lane id=":309_12_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="15.04" shape="1055.25,508.79 1055.07,508.21 1054.35,503.20 1054.25,498.15 1054.90,493.88"/>
    </edge>
    <edge id=":309_3" function="internal">
        <lane id=":309_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="16.62" shape="1057.97,494.78 1057.30,498.71 1057.35,503.02 1058.04,507.29 1059.27,511.10"/>
    </edge>
    <edge id=":309_4" function="internal">
        <lane id=":309_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="18.87" shape="1057.97,494.78 1056.48,498.87 1054.37,503.49 1051.98,507.98 1049.67,511.67"/>
    </edge>
    <edge id=":309_5" function="internal">
        <lane id=":309_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.48" length="15.98" shape="1057.97,494.78 1056.05,499.04 1053.43,501.08 1050.12,500.90 1046.11,498.49"/>
    </edge>
    <edge id=":309_6" function="internal">
        <lane id=":309_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.82" length="9.13" shape="1048.12,496.00 1050.41,497.38 1052.30,497.48 1053.80,496.32 1054.90,493.88"/>
    </edge>
    <edge id=":309_7" function="internal">
        <lane id=":309_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="18.88" shape="1048.12,496.00 1051.23,499.04 1054.41,503.00 1057.24,507.24 1059.27,511.10"/>
    </edge>
    <edge id=":309_8" function="internal">
        <lane id=":309_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="5.52" shape="1048.12,496.00 1051.22,499.40 1051.52,500.27"/>
    </edge>
    <edge id=":309_13" function="internal">
        <lane id=":309_13_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="12.17" shape="1051.52,500.27 1052.51,503.15 1052.00,507.24 1049.67,511.67"/>
    </edge>
    <edge id=":309_9" function="internal">
        <lane id=":309_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.81" length="12.78" shape="1047.05,509.83 1048.77,506.59 1049.19,503.62 1048.30,500.92 1046.11,498.49"/>
    </edge>
    <edge id=":309_10" function="internal">
        <lane id=":309_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="17.83" shape="1047.05,509.83 1049.29,506.29 1051.53,502.12 1053.48,497.82 1054.90,493.88"/>
    </edge>
    <edge id=":309_11" function="internal">
        <lane id=":309_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.39" length="17.03" shape="1047.05,509.83 1050.53,506.04 1053.73,504.98 1056.64,506.67 1059.27,511.10"/>
    </edge>
    <edge id=":31_0" function="internal">
        <lane id=":31_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.52" length="9.51" shape="69.07,804.21 67.90,801.47 66.48,800.40 64.80,800.99 62.86,803.25"/>
    </edge>
    <edge id=":31_1" function="internal">
        <lane id=":31_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="22.46" shape="69.07,804.21 67.31,798.19 65.79,793.65 63.88,789.27 60.94,783.75"/>
        <lane id=":31_1_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="22.46" shape="72.14,803.31 70.34,797.19 68.72,792.41 66.72,787.81 63.73,782.18"/>
    </edge>
    <edge id=":31_3" function="internal">
        <lane id=":31_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="6.77" shape="72.14,803.31 70.90,796.66"/>
    </edge>
    <edge id=":31_14" function="internal">
        <lane id=":31_14_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="18.24" shape="70.90,796.66 71.21,790.51 73.07,784.88 76.48,779.75"/>
    </edge>
    <edge id=":31_4" function="internal">
        <lane id=":31_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="20.39" shape="78.91,781.84 77.09,785.14 76.38,789.52 76.78,794.98 78.28,801.52"/>
    </edge>
    <edge id=":31_5" function="internal">
        <lane id=":31_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="26.76" shape="78.91,781.84 75.42,786.20 70.70,792.41 66.08,798.68 62.86,803.25"/>
    </edge>
    <edge id=":31_6" function="internal">
        <lane id=":31_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.23" length="19.08" shape="78.91,781.84 74.47,785.91 70.47,787.33 66.88,786.08 63.73,782.18"/>
    </edge>
    <edge id=":31_7" function="internal">
        <lane id=":31_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.89" length="9.11" shape="69.31,779.04 70.91,781.14 72.64,781.96 74.50,781.50 76.48,779.75"/>
    </edge>
    <edge id=":31_8" function="internal">
        <lane id=":31_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="23.92" shape="69.31,779.04 72.38,784.88 74.58,789.95 76.39,795.19 78.28,801.52"/>
        <lane id=":31_8_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="23.92" shape="66.52,780.61 69.55,786.34 71.65,791.18 73.36,796.19 75.21,802.42"/>
    </edge>
    <edge id=":31_10" function="internal">
        <lane id=":31_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="4.81" shape="66.52,780.61 68.12,785.14"/>
    </edge>
    <edge id=":31_15" function="internal">
        <lane id=":31_15_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="19.32" shape="68.12,785.14 68.26,785.53 68.23,790.94 66.43,796.84 62.86,803.25"/>
    </edge>
    <edge id=":31_11" function="internal">
        <lane id=":31_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="18.74" shape="60.20,801.47 62.43,797.10 63.29,792.69 62.80,788.24 60.94,783.75"/>
    </edge>
    <edge id=":31_12" function="internal">
        <lane id=":31_12_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="27.15" shape="60.20,801.47 63.46,796.86 68.16,790.48 72.95,784.16 76.48,779.75"/>
    </edge>
    <edge id=":31_13" function="internal">
        <lane id=":31_13_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.16" length="22.69" shape="60.20,801.47 64.99,795.78 69.09,794.04 72.49,796.25 75.21,802.42"/>
    </edge>
    <edge id=":315_0" function="internal">
        <lane id=":315_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="20.18" shape="1100.16,606.62 1101.43,611.47 1100.98,616.08 1098.81,620.44 1094.92,624.57"/>
    </edge>
    <edge id=":315_1" function="internal">
        <lane id=":315_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.62" length="18.02" shape="1100.16,606.62 1101.43,611.51 1100.35,614.74 1096.92,616.30 1091.13,616.21"/>
    </edge>
    <edge id=":315_2" function="internal">
        <lane id=":315_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.95" length="10.40" shape="1091.55,613.04 1095.04,613.13 1097.14,612.30 1097.87,610.55 1097.22,607.88"/>
    </edge>
    <edge id=":315_3" function="internal">
        <lane id=":315_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.40" length="18.73" shape="1091.55,613.04 1097.28,614.49 1099.76,616.90 1098.97,620.26 1094.92,624.57"/>
    </edge>
    <edge id=":315_4" function="internal">
        <lane id=":315_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.50" length="9.61" shape="1092.86,622.13 1094.94,619.91 1095.34,618.19 1094.07,616.96 1091.13,616.21"/>
    </edge>
    <edge id=":315_5" function="internal">
        <lane id=":315_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="16.07" shape="1092.86,622.13 1096.01,618.80 1097.79,615.32 1098.19,611.68 1097.22,607.88"/>
    </edge>
    <edge id=":318_0" function="internal">
        <lane id=":318_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="22.80" shape="958.78,834.53 952.40,812.64"/>
    </edge>
    <edge id=":318_1" function="internal">
        <lane id=":318_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="25.06" shape="958.78,834.53 957.72,828.61 958.05,822.65 959.77,816.63 962.89,810.57"/>
    </edge>
    <edge id=":318_2" function="internal">
        <lane id=":318_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="20.55" shape="958.78,834.53 957.94,828.78 959.35,824.65 963.00,822.15 968.88,821.27"/>
    </edge>
    <edge id=":318_3" function="internal">
        <lane id=":318_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.57" length="11.21" shape="968.94,827.66 965.18,828.07 962.75,829.20 961.63,831.05 961.85,833.62"/>
    </edge>
    <edge id=":318_4" function="internal">
        <lane id=":318_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="24.18" shape="968.94,827.66 963.32,826.77 958.69,823.97 955.05,819.26 952.40,812.64"/>
    </edge>
    <edge id=":318_5" function="internal">
        <lane id=":318_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.13" length="21.08" shape="968.91,824.47 962.98,823.65 960.00,821.06 959.97,816.70 962.89,810.57"/>
    </edge>
    <edge id=":318_6" function="internal">
        <lane id=":318_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.62" length="9.29" shape="965.60,812.26 964.43,814.83 964.58,816.65 966.05,817.73 968.85,818.07"/>
    </edge>
    <edge id=":318_7" function="internal">
        <lane id=":318_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="22.35" shape="965.60,812.26 962.80,817.71 961.24,823.08 960.92,828.38 961.85,833.62"/>
    </edge>
    <edge id=":318_8" function="internal">
        <lane id=":318_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.68" length="20.29" shape="965.60,812.26 961.35,817.77 957.73,819.67 954.75,817.96 952.40,812.64"/>
    </edge>
    <edge id=":318_9" function="internal">
        <lane id=":318_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.89" length="11.24" shape="955.48,811.77 956.73,814.43 958.37,815.12 960.43,813.83 962.89,810.57"/>
    </edge>
    <edge id=":318_10" function="internal">
        <lane id=":318_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="17.82" shape="955.48,811.77 957.34,815.96 960.20,818.94 964.04,820.71 968.88,821.27"/>
    </edge>
    <edge id=":318_11" function="internal">
        <lane id=":318_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="22.76" shape="955.48,811.77 961.85,833.62"/>
    </edge>
    <edge id=":320_0" function="internal">
        <lane id=":320_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.46" length="10.25" shape="1013.76,745.27 1013.09,741.95 1011.96,740.63 1010.36,741.31 1008.29,743.99"/>
    </edge>
    <edge id=":320_1" function="internal">
        <lane id=":320_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="17.36" shape="1013.76,745.27 1012.80,739.78 1011.15,735.55 1008.81,732.60 1005.76,730.92"/>
    </edge>
    <edge id=":320_2" function="internal">
        <lane id=":320_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="20.51" shape="1013.76,745.27 1013.52,740.64 1013.63,734.95 1014.22,729.35 1015.44,724.97"/>
    </edge>
    <edge id=":320_3" function="internal">
        <lane id=":320_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="18.84" shape="1018.35,726.31 1017.17,730.44 1016.67,735.47 1016.66,740.58 1016.94,744.95"/>
    </edge>
    <edge id=":320_4" function="internal">
        <lane id=":320_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="20.34" shape="1018.35,726.31 1016.26,730.39 1013.52,735.26 1010.69,740.08 1008.29,743.99"/>
    </edge>
    <edge id=":320_5" function="internal">
        <lane id=":320_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="14.84" shape="1018.35,726.31 1016.26,729.39 1013.47,731.18 1009.97,731.69 1005.76,730.92"/>
    </edge>
    <edge id=":320_6" function="internal">
        <lane id=":320_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.22" length="10.18" shape="1006.71,727.86 1009.68,728.43 1012.12,728.14 1014.04,726.98 1015.44,724.97"/>
    </edge>
    <edge id=":320_7" function="internal">
        <lane id=":320_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="21.11" shape="1006.71,727.86 1010.65,729.95 1013.67,733.50 1015.77,738.50 1016.94,744.95"/>
    </edge>
    <edge id=":320_8" function="internal">
        <lane id=":320_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="19.41" shape="1006.71,727.86 1010.48,730.00 1012.00,733.41 1011.27,738.07 1008.29,743.99"/>
    </edge>
    <edge id=":320_9" function="internal">
        <lane id=":320_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.15" length="13.31" shape="1005.58,742.29 1007.84,737.99 1008.62,734.66 1007.93,732.30 1005.76,730.92"/>
    </edge>
    <edge id=":320_10" function="internal">
        <lane id=":320_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="19.95" shape="1005.58,742.29 1007.94,738.44 1010.72,733.74 1013.39,728.99 1015.44,724.97"/>
    </edge>
    <edge id=":320_11" function="internal">
        <lane id=":320_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.56" length="21.32" shape="1005.58,742.29 1009.88,736.72 1013.21,735.30 1015.56,738.05 1016.94,744.95"/>
    </edge>
    <edge id=":323_0" function="internal">
        <lane id=":323_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="24.96" shape="1038.45,809.91 1041.36,815.92 1042.88,821.92 1043.02,827.91 1041.77,833.88"/>
    </edge>
    <edge id=":323_1" function="internal">
        <lane id=":323_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.14" length="20.68" shape="1038.45,809.91 1041.18,815.96 1041.09,820.30 1038.18,822.93 1032.46,823.85"/>
    </edge>
    <edge id=":323_2" function="internal">
        <lane id=":323_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.66" length="9.25" shape="1032.40,817.45 1035.16,817.06 1036.62,815.95 1036.81,814.11 1035.70,811.56"/>
    </edge>
    <edge id=":323_3" function="internal">
        <lane id=":323_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="20.27" shape="1032.43,820.65 1038.15,821.43 1041.61,823.89 1042.82,828.04 1041.77,833.88"/>
    </edge>
    <edge id=":323_4" function="internal">
        <lane id=":323_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.33" length="10.57" shape="1038.73,832.89 1039.06,830.31 1038.13,828.47 1035.95,827.39 1032.50,827.05"/>
    </edge>
    <edge id=":323_5" function="internal">
        <lane id=":323_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="22.22" shape="1038.73,832.89 1039.83,827.60 1039.69,822.28 1038.31,816.93 1035.70,811.56"/>
    </edge>
    <edge id=":325_0" function="internal">
        <lane id=":325_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.90" length="14.03" shape="1009.67,955.49 1008.64,950.57 1007.54,948.91 1006.38,950.52 1005.16,955.40"/>
    </edge>
    <edge id=":325_1" function="internal">
        <lane id=":325_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="31.95" shape="1009.67,955.49 1008.33,949.21 1005.92,939.91 1003.13,930.75 1000.68,924.89"/>
    </edge>
    <edge id=":325_2" function="internal">
        <lane id=":325_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="33.24" shape="1009.67,955.49 1009.13,948.89 1008.80,938.83 1008.89,928.81 1009.65,922.32"/>
    </edge>
    <edge id=":325_3" function="internal">
        <lane id=":325_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="31.77" shape="1012.69,923.31 1011.95,929.57 1011.90,939.09 1012.28,948.64 1012.83,955.01"/>
    </edge>
    <edge id=":325_4" function="internal">
        <lane id=":325_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="32.97" shape="1012.69,923.31 1010.99,929.64 1008.70,939.30 1006.52,948.98 1005.16,955.40"/>
    </edge>
    <edge id=":325_5" function="internal">
        <lane id=":325_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.38" length="4.09" shape="1012.69,923.31 1010.96,927.02"/>
    </edge>
    <edge id=":325_12" function="internal">
        <lane id=":325_12_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.38" length="14.01" shape="1010.96,927.02 1010.31,928.42 1007.52,930.39 1004.31,929.21 1000.68,924.89"/>
    </edge>
    <edge id=":325_6" function="internal">
        <lane id=":325_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.53" length="9.47" shape="1003.37,923.15 1005.26,925.41 1006.94,926.02 1008.40,924.99 1009.65,922.32"/>
    </edge>
    <edge id=":325_7" function="internal">
        <lane id=":325_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="33.30" shape="1003.37,923.15 1005.89,929.20 1008.84,938.80 1011.42,948.53 1012.83,955.01"/>
    </edge>
    <edge id=":325_8" function="internal">
        <lane id=":325_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="32.49" shape="1003.37,923.15 1004.93,929.27 1005.64,939.00 1005.66,948.88 1005.16,955.40"/>
    </edge>
    <edge id=":325_9" function="internal">
        <lane id=":325_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="30.13" shape="1002.01,954.79 1002.59,948.64 1002.73,939.57 1002.18,930.64 1000.68,924.89"/>
    </edge>
    <edge id=":325_10" function="internal">
        <lane id=":325_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="33.36" shape="1002.01,954.79 1003.39,948.32 1005.61,938.50 1007.94,928.71 1009.65,922.32"/>
    </edge>
    <edge id=":325_11" function="internal">
        <lane id=":325_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.07" length="2.22" shape="1002.01,954.79 1003.18,952.91"/>
    </edge>
    <edge id=":325_13" function="internal">
        <lane id=":325_13_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.07" length="12.75" shape="1003.18,952.91 1004.06,951.50 1007.51,950.46 1010.92,951.64 1012.83,955.01"/>
    </edge>
    <edge id=":329_0" function="internal">
        <lane id=":329_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.36" length="13.13" shape="1041.34,1020.86 1043.13,1024.54 1042.96,1027.00 1040.83,1028.23 1036.73,1028.23"/>
    </edge>
    <edge id=":329_1" function="internal">
        <lane id=":329_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.05" length="4.38" shape="1037.11,1025.05 1038.48,1025.05 1039.19,1024.64 1039.25,1023.82 1038.65,1022.59"/>
    </edge>
    <edge id=":33_0" function="internal">
        <lane id=":33_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="13.66" shape="154.52,705.43 152.05,705.85 149.31,707.14 146.31,709.29 143.05,712.30"/>
    </edge>
    <edge id=":33_1" function="internal">
        <lane id=":33_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="15.90" shape="154.52,705.43 150.64,705.29 146.59,704.94 142.56,704.46 138.70,703.94"/>
    </edge>
    <edge id=":33_2" function="internal">
        <lane id=":33_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="15.48" shape="139.14,700.77 142.94,701.29 146.82,701.75 150.72,702.09 154.54,702.23"/>
    </edge>
    <edge id=":33_3" function="internal">
        <lane id=":33_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.38" length="5.24" shape="139.14,700.77 144.20,702.14"/>
    </edge>
    <edge id=":33_6" function="internal">
        <lane id=":33_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.38" length="12.48" shape="144.20,702.14 144.42,702.20 146.82,704.60 146.37,707.96 143.05,712.30"/>
    </edge>
    <edge id=":33_4" function="internal">
        <lane id=":33_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.56" length="9.40" shape="140.77,710.05 142.53,707.75 142.77,705.97 141.49,704.70 138.70,703.94"/>
    </edge>
    <edge id=":33_5" function="internal">
        <lane id=":33_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="16.21" shape="140.77,710.05 144.53,706.62 148.08,704.17 151.42,702.71 154.54,702.23"/>
    </edge>
    <edge id=":335_0" function="internal">
        <lane id=":335_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.65" length="4.67" shape="1122.24,371.34 1123.62,370.93 1124.49,371.13 1124.85,371.95 1124.70,373.38"/>
    </edge>
    <edge id=":36_0" function="internal">
        <lane id=":36_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="19.63" shape="3.28,902.79 1.43,898.42 1.05,893.88 2.16,889.18 4.73,884.31"/>
    </edge>
    <edge id=":36_1" function="internal">
        <lane id=":36_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.74" length="17.58" shape="3.28,902.79 1.51,898.39 2.15,895.03 5.20,892.72 10.65,891.45"/>
    </edge>
    <edge id=":36_2" function="internal">
        <lane id=":36_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.15" length="10.56" shape="11.01,894.63 7.57,895.39 5.59,896.73 5.07,898.64 6.02,901.13"/>
    </edge>
    <edge id=":36_3" function="internal">
        <lane id=":36_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.39" length="18.34" shape="11.01,894.63 5.27,894.59 2.31,892.85 2.13,889.43 4.73,884.31"/>
    </edge>
    <edge id=":36_4" function="internal">
        <lane id=":36_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.52" length="9.52" shape="7.39,886.09 6.04,888.75 6.13,890.53 7.67,891.43 10.65,891.45"/>
    </edge>
    <edge id=":36_5" function="internal">
        <lane id=":36_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="15.99" shape="7.39,886.09 5.25,890.11 4.30,893.96 4.56,897.63 6.02,901.13"/>
    </edge>
    <edge id=":4_0" function="internal">
        <lane id=":4_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.52" length="4.04" shape="177.83,15.68 176.72,15.27 175.90,15.11 175.07,15.20 173.93,15.52"/>
    </edge>
    <edge id=":4_1" function="internal">
        <lane id=":4_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="9.18" shape="172.97,12.47 181.43,6.78"/>
        <lane id=":4_1_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="9.18" shape="172.97,12.47 175.16,11.35 176.64,10.13 178.10,9.40 180.23,9.75"/>
    </edge>
    <edge id=":40_0" function="internal">
        <lane id=":40_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.91" length="9.10" shape="109.00,915.36 106.64,914.21 104.71,914.25 103.24,915.48 102.21,917.90"/>
    </edge>
    <edge id=":40_1" function="internal">
        <lane id=":40_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="22.93" shape="109.00,915.36 103.17,911.28 98.08,907.63 93.65,904.71 89.84,902.84"/>
    </edge>
    <edge id=":40_2" function="internal">
        <lane id=":40_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="6.68" shape="110.79,912.70 105.79,908.85 105.56,908.57"/>
    </edge>
    <edge id=":40_14" function="internal">
        <lane id=":40_14_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="15.89" shape="105.56,908.57 102.68,905.09 100.59,900.57 98.69,894.46"/>
    </edge>
    <edge id=":40_3" function="internal">
        <lane id=":40_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="18.17" shape="104.84,892.67 106.34,897.83 107.79,901.35 110.15,904.21 114.36,907.39"/>
    </edge>
    <edge id=":40_4" function="internal">
        <lane id=":40_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="24.59" shape="101.76,893.56 103.20,900.74 103.52,907.52 103.08,913.41 102.21,917.90"/>
    </edge>
    <edge id=":40_5" function="internal">
        <lane id=":40_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.14" length="4.50" shape="101.76,893.56 102.41,898.02"/>
    </edge>
    <edge id=":40_15" function="internal">
        <lane id=":40_15_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.14" length="17.19" shape="102.41,898.02 102.66,899.77 100.97,903.39 96.69,904.41 89.84,902.84"/>
    </edge>
    <edge id=":40_6" function="internal">
        <lane id=":40_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.58" length="9.37" shape="90.90,899.82 93.71,900.43 95.43,899.88 96.07,898.19 95.62,895.35"/>
    </edge>
    <edge id=":40_7" function="internal">
        <lane id=":40_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="24.41" shape="90.90,899.82 95.39,900.92 101.28,902.14 107.85,904.09 114.36,907.39"/>
        <lane id=":40_7_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="24.41" shape="90.90,899.82 95.11,901.33 100.39,903.46 106.35,906.33 112.57,910.05"/>
    </edge>
    <edge id=":40_9" function="internal">
        <lane id=":40_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="23.89" shape="90.90,899.82 97.14,902.90 101.11,906.94 102.80,911.94 102.21,917.90"/>
    </edge>
    <edge id=":40_10" function="internal">
        <lane id=":40_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="19.02" shape="99.12,917.08 99.54,912.43 98.14,908.50 94.90,905.31 89.84,902.84"/>
    </edge>
    <edge id=":40_11" function="internal">
        <lane id=":40_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="22.54" shape="99.12,917.08 99.51,913.00 98.90,908.00 97.53,902.12 95.62,895.35"/>
        <lane id=":40_11_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="22.54" shape="99.12,917.08 99.99,912.86 100.44,907.56 100.12,901.36 98.69,894.46"/>
    </edge>
    <edge id=":40_13" function="internal">
        <lane id=":40_13_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.24" length="18.95" shape="99.12,917.08 101.33,911.53 104.30,908.51 108.05,908.01 112.57,910.05"/>
    </edge>
    <edge id=":42_0" function="internal">
        <lane id=":42_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="20.47" shape="68.62,997.00 62.57,997.16 57.61,995.99 53.74,993.50 50.97,989.68"/>
    </edge>
    <edge id=":42_1" function="internal">
        <lane id=":42_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.45" length="8.66" shape="68.62,997.00 62.22,997.10 60.24,996.01"/>
    </edge>
    <edge id=":42_6" function="internal">
        <lane id=":42_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.45" length="11.17" shape="60.24,996.01 59.14,995.40 59.39,991.90 62.96,986.58"/>
    </edge>
    <edge id=":42_2" function="internal">
        <lane id=":42_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.46" length="9.87" shape="65.41,988.64 63.63,991.29 63.51,993.03 65.04,993.88 68.22,993.83"/>
    </edge>
    <edge id=":42_3" function="internal">
        <lane id=":42_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.98" length="18.51" shape="65.41,988.64 60.98,992.90 57.09,994.49 53.76,993.41 50.97,989.68"/>
    </edge>
    <edge id=":42_4" function="internal">
        <lane id=":42_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.45" length="11.64" shape="53.83,988.25 55.48,990.31 57.55,990.72 60.04,989.48 62.96,986.58"/>
    </edge>
    <edge id=":42_5" function="internal">
        <lane id=":42_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="16.51" shape="53.83,988.25 56.02,991.20 59.15,993.12 63.22,993.99 68.22,993.83"/>
    </edge>
    <edge id=":49_0" function="internal">
        <lane id=":49_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="22.63" shape="192.79,993.25 188.05,991.91 181.77,990.80 175.43,990.04 170.48,989.80"/>
    </edge>
    <edge id=":49_1" function="internal">
        <lane id=":49_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="22.14" shape="192.79,993.25 189.01,991.42 184.82,988.57 180.49,984.50 176.29,978.98"/>
    </edge>
    <edge id=":49_2" function="internal">
        <lane id=":49_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.42" length="17.66" shape="192.79,993.25 188.13,990.64 186.41,987.71 187.64,984.48 191.82,980.94"/>
    </edge>
    <edge id=":49_3" function="internal">
        <lane id=":49_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.64" length="9.54" shape="193.57,983.61 191.29,985.54 190.59,987.30 191.49,988.87 193.98,990.28"/>
    </edge>
    <edge id=":49_4" function="internal">
        <lane id=":49_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="24.03" shape="193.57,983.61 188.90,985.73 182.33,987.71 175.61,989.19 170.48,989.80"/>
    </edge>
    <edge id=":49_5" function="internal">
        <lane id=":49_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="20.43" shape="193.57,983.61 188.71,985.80 184.21,985.76 180.07,983.48 176.29,978.98"/>
    </edge>
    <edge id=":49_6" function="internal">
        <lane id=":49_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.61" length="12.84" shape="181.68,975.52 184.35,979.05 186.93,981.12 189.42,981.75 191.82,980.94"/>
    </edge>
    <edge id=":49_7" function="internal">
        <lane id=":49_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="19.48" shape="181.68,975.52 185.13,980.98 188.03,985.23 190.83,988.32 193.98,990.28"/>
    </edge>
    <edge id=":49_8" function="internal">
        <lane id=":49_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.14" length="20.94" shape="178.98,977.25 181.41,982.65 180.80,986.54 177.16,988.92 170.48,989.80"/>
    </edge>
    <edge id=":49_9" function="internal">
        <lane id=":49_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.64" length="9.28" shape="170.43,986.60 173.21,986.19 174.66,985.07 174.79,983.25 173.60,980.71"/>
    </edge>
    <edge id=":49_10" function="internal">
        <lane id=":49_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="22.26" shape="170.43,986.60 175.30,986.07 181.43,984.77 187.42,982.97 191.82,980.94"/>
    </edge>
    <edge id=":49_11" function="internal">
        <lane id=":49_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="23.89" shape="170.43,986.60 175.57,986.88 182.34,987.71 189.04,988.91 193.98,990.28"/>
    </edge>
    <edge id=":52_0" function="internal">
        <lane id=":52_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="16.17" shape="287.31,62.68 285.06,60.09 282.33,58.20 278.79,56.55 274.10,54.65"/>
        <lane id=":52_0_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="16.17" shape="287.31,62.68 285.30,59.64 283.07,56.78 279.96,54.11 275.30,51.68"/>
    </edge>
    <edge id=":52_2" function="internal">
        <lane id=":52_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="17.30" shape="287.31,62.68 284.73,57.88 284.03,53.78 285.20,50.36 288.23,47.62"/>
    </edge>
    <edge id=":52_3" function="internal">
        <lane id=":52_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.42" length="9.16" shape="291.53,53.11 289.60,54.69 288.70,56.52 288.81,58.58 289.95,60.87"/>
    </edge>
    <edge id=":52_4" function="internal">
        <lane id=":52_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="18.16" shape="291.53,53.11 287.24,55.13 282.90,56.06 278.52,55.90 274.10,54.65"/>
        <lane id=":52_4_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="15.19" shape="289.88,50.37 286.28,52.07 282.65,52.85 278.99,52.73 275.30,51.68"/>
    </edge>
    <edge id=":52_6" function="internal">
        <lane id=":52_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="9.26" shape="277.70,45.75 279.92,46.37 282.14,46.43 284.36,45.94 286.58,44.88"/>
        <lane id=":52_6_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="12.23" shape="276.50,48.72 279.46,49.55 282.40,49.64 285.32,49.00 288.23,47.62"/>
    </edge>
    <edge id=":52_8" function="internal">
        <lane id=":52_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="18.49" shape="276.50,48.72 281.75,51.47 285.32,54.52 287.84,57.71 289.95,60.87"/>
    </edge>
    <edge id=":55_0" function="internal">
        <lane id=":55_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="13.70" shape="337.64,132.18 334.06,131.28 331.48,131.17 328.92,131.80 325.41,133.08"/>
        <lane id=":55_0_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="13.70" shape="338.57,129.12 334.40,128.05 331.39,127.90 328.40,128.59 324.30,130.07"/>
    </edge>
    <edge id=":55_2" function="internal">
        <lane id=":55_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="4.44" shape="338.57,129.12 334.51,127.34"/>
    </edge>
    <edge id=":55_3" function="internal">
        <lane id=":55_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="3.08" shape="338.57,129.12 335.85,127.67"/>
    </edge>
    <edge id=":55_14" function="internal">
        <lane id=":55_14_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="14.74" shape="334.51,127.34 332.98,126.66 329.18,123.58 326.52,120.24 324.37,116.98"/>
    </edge>
    <edge id=":55_15" function="internal">
        <lane id=":55_15_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="14.00" shape="335.85,127.67 335.10,127.27 333.14,124.27 332.67,120.12 333.71,114.83"/>
    </edge>
    <edge id=":55_4" function="internal">
        <lane id=":55_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.57" length="9.24" shape="336.77,115.76 336.36,118.32 336.83,120.38 338.19,121.94 340.42,123.00"/>
    </edge>
    <edge id=":55_5" function="internal">
        <lane id=":55_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="19.68" shape="336.77,115.76 334.74,120.77 331.98,124.82 328.51,127.92 324.30,130.07"/>
    </edge>
    <edge id=":55_6" function="internal">
        <lane id=":55_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.47" length="18.56" shape="336.77,115.76 334.47,120.86 331.63,122.76 328.27,121.47 324.37,116.98"/>
    </edge>
    <edge id=":55_7" function="internal">
        <lane id=":55_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.66" length="9.96" shape="327.02,115.17 329.14,117.65 330.97,118.42 332.49,117.48 333.71,114.83"/>
    </edge>
    <edge id=":55_8" function="internal">
        <lane id=":55_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="17.02" shape="327.02,115.17 329.04,118.28 331.34,121.26 334.60,123.93 339.50,126.06"/>
    </edge>
    <edge id=":55_9" function="internal">
        <lane id=":55_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.32" length="18.36" shape="327.02,115.17 329.70,120.28 330.14,124.46 328.34,127.72 324.30,130.07"/>
    </edge>
    <edge id=":55_10" function="internal">
        <lane id=":55_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.04" length="9.07" shape="322.10,124.06 324.38,122.84 325.51,121.25 325.51,119.30 324.37,116.98"/>
    </edge>
    <edge id=":55_11" function="internal">
        <lane id=":55_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="15.31" shape="322.10,124.06 326.54,122.12 329.95,119.94 332.35,117.51 333.71,114.83"/>
    </edge>
    <edge id=":55_12" function="internal">
        <lane id=":55_12_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="17.88" shape="322.10,124.06 327.37,122.19 331.20,121.35 335.07,121.60 340.42,123.00"/>
        <lane id=":55_12_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="17.88" shape="323.20,127.07 327.88,125.39 331.30,124.62 334.73,124.82 339.50,126.06"/>
    </edge>
    <edge id=":57_0" function="internal">
        <lane id=":57_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="19.30" shape="298.93,253.10 294.66,253.45 290.76,255.30 287.23,258.68 284.08,263.57"/>
    </edge>
    <edge id=":57_1" function="internal">
        <lane id=":57_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="26.43" shape="298.93,253.10 294.15,253.39 287.75,254.54 280.42,255.98 272.85,257.11"/>
        <lane id=":57_1_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="26.43" shape="298.93,253.10 294.10,252.89 287.58,252.95 280.14,253.29 272.52,253.93"/>
    </edge>
    <edge id=":57_3" function="internal">
        <lane id=":57_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="26.70" shape="298.93,253.10 294.27,251.79 288.37,248.80 282.13,244.53 276.44,239.36"/>
    </edge>
    <edge id=":57_4" function="internal">
        <lane id=":57_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="23.78" shape="281.12,234.99 286.13,240.35 290.86,245.02 295.25,248.42 299.22,249.92"/>
    </edge>
    <edge id=":57_5" function="internal">
        <lane id=":57_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="30.85" shape="281.12,234.99 285.62,241.40 287.61,248.30 287.09,255.69 284.08,263.57"/>
    </edge>
    <edge id=":57_6" function="internal">
        <lane id=":57_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="23.22" shape="278.78,237.17 282.05,242.71 281.90,247.89 278.62,251.90 272.52,253.93"/>
    </edge>
    <edge id=":57_7" function="internal">
        <lane id=":57_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.56" length="9.41" shape="271.85,247.56 274.68,246.91 275.99,245.68 275.80,243.89 274.10,241.54"/>
    </edge>
    <edge id=":57_8" function="internal">
        <lane id=":57_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="27.08" shape="272.18,250.75 279.90,250.11 287.57,249.77 294.30,249.70 299.22,249.92"/>
    </edge>
    <edge id=":57_9" function="internal">
        <lane id=":57_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="2.11" shape="272.18,250.75 274.29,250.75"/>
    </edge>
    <edge id=":57_13" function="internal">
        <lane id=":57_13_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="22.39" shape="274.29,250.75 280.32,250.77 285.01,252.92 286.27,257.18 284.08,263.57"/>
    </edge>
    <edge id=":57_10" function="internal">
        <lane id=":57_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.45" length="12.81" shape="281.25,262.08 281.94,259.45 280.77,257.74 277.74,256.96 272.85,257.11"/>
    </edge>
    <edge id=":57_11" function="internal">
        <lane id=":57_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="24.91" shape="281.25,262.08 283.16,256.44 283.00,250.78 280.76,245.08 276.44,239.36"/>
    </edge>
    <edge id=":57_12" function="internal">
        <lane id=":57_12_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="23.09" shape="281.25,262.08 284.97,256.37 289.20,252.44 293.96,250.29 299.22,249.92"/>
    </edge>
    <edge id=":6_0" function="internal">
        <lane id=":6_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.19" length="5.87" shape="33.89,239.08 33.11,237.74 32.82,236.38 32.99,235.01 33.64,233.60"/>
    </edge>
    <edge id=":6_1" function="internal">
        <lane id=":6_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.96" length="1.96" shape="36.35,235.31 36.13,235.78 36.07,236.24 36.17,236.69 36.43,237.14"/>
    </edge>
    <edge id=":63_0" function="internal">
        <lane id=":63_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="13.35" shape="323.25,382.27 320.08,382.80 317.16,384.06 314.51,386.06 312.11,388.79"/>
    </edge>
    <edge id=":63_1" function="internal">
        <lane id=":63_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="16.07" shape="323.25,382.27 318.39,382.37 315.06,382.07 311.76,381.40 306.98,380.39"/>
        <lane id=":63_1_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="16.07" shape="323.09,379.07 318.46,379.16 315.30,378.87 312.16,378.22 307.60,377.25"/>
    </edge>
    <edge id=":63_3" function="internal">
        <lane id=":63_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="14.51" shape="308.84,370.97 312.94,371.86 315.76,372.46 318.61,372.75 322.78,372.68"/>
        <lane id=":63_3_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="14.51" shape="308.22,374.11 312.55,375.04 315.53,375.67 318.54,375.96 322.94,375.88"/>
    </edge>
    <edge id=":63_5" function="internal">
        <lane id=":63_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.17" length="4.97" shape="308.22,374.11 312.88,375.83"/>
    </edge>
    <edge id=":63_8" function="internal">
        <lane id=":63_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.17" length="14.84" shape="312.88,375.83 313.26,375.97 315.59,379.04 315.21,383.31 312.11,388.79"/>
    </edge>
    <edge id=":63_6" function="internal">
        <lane id=":63_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.77" length="9.16" shape="309.53,386.90 310.81,384.52 310.82,382.64 309.54,381.27 306.98,380.39"/>
    </edge>
    <edge id=":63_7" function="internal">
        <lane id=":63_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="17.79" shape="309.53,386.90 313.32,382.18 316.82,378.77 320.02,376.67 322.94,375.88"/>
    </edge>
    <edge id=":68_0" function="internal">
        <lane id=":68_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="14.85" shape="239.84,485.98 237.70,489.02 235.75,492.17 233.93,495.39 232.17,498.68"/>
    </edge>
    <edge id=":68_1" function="internal">
        <lane id=":68_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="15.63" shape="239.84,485.98 237.55,488.19 234.43,489.85 230.48,490.97 225.71,491.54"/>
    </edge>
    <edge id=":68_2" function="internal">
        <lane id=":68_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="12.86" shape="225.53,488.34 229.60,487.88 232.92,487.01 235.48,485.74 237.28,484.05"/>
    </edge>
    <edge id=":68_3" function="internal">
        <lane id=":68_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.40" length="16.93" shape="225.53,488.34 230.62,488.72 233.42,490.57 233.94,493.89 232.17,498.68"/>
    </edge>
    <edge id=":68_4" function="internal">
        <lane id=":68_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.65" length="9.26" shape="229.34,497.19 230.31,494.57 230.03,492.76 228.49,491.74 225.71,491.54"/>
    </edge>
    <edge id=":68_5" function="internal">
        <lane id=":68_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="15.37" shape="229.34,497.19 231.14,493.83 233.06,490.46 235.10,487.16 237.28,484.05"/>
    </edge>
    <edge id=":71_0" function="internal">
        <lane id=":71_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="17.28" shape="328.36,611.11 325.79,607.86 322.73,604.46 319.35,601.46 315.87,599.40"/>
    </edge>
    <edge id=":71_1" function="internal">
        <lane id=":71_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="30.25" shape="328.36,611.11 325.69,605.31 325.93,598.90 329.10,591.88 335.18,584.26"/>
    </edge>
    <edge id=":71_2" function="internal">
        <lane id=":71_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="26.42" shape="328.36,611.11 325.76,604.91 327.73,600.17 333.14,596.68 340.88,594.24"/>
    </edge>
    <edge id=":71_3" function="internal">
        <lane id=":71_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.59" length="16.68" shape="342.33,600.47 335.89,602.35 331.83,604.43 330.18,606.71 330.92,609.19"/>
    </edge>
    <edge id=":71_4" function="internal">
        <lane id=":71_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="26.76" shape="342.33,600.47 334.74,601.53 327.19,601.49 320.59,600.68 315.87,599.40"/>
    </edge>
    <edge id=":71_5" function="internal">
        <lane id=":71_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.18" length="2.50" shape="341.61,597.36 339.12,597.14"/>
    </edge>
    <edge id=":71_12" function="internal">
        <lane id=":71_12_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.18" length="17.21" shape="339.12,597.14 336.49,596.91 333.34,593.70 332.72,589.04 335.18,584.26"/>
    </edge>
    <edge id=":71_6" function="internal">
        <lane id=":71_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.48" length="10.72" shape="337.50,586.47 335.25,589.30 334.94,591.02 336.58,591.63 340.16,591.12"/>
    </edge>
    <edge id=":71_7" function="internal">
        <lane id=":71_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="25.73" shape="337.50,586.47 332.13,593.10 329.25,599.09 328.84,604.46 330.92,609.19"/>
    </edge>
    <edge id=":71_8" function="internal">
        <lane id=":71_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="26.20" shape="337.50,586.47 330.56,593.15 324.64,597.53 319.74,599.61 315.87,599.40"/>
    </edge>
    <edge id=":71_9" function="internal">
        <lane id=":71_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="22.49" shape="317.06,596.44 319.96,596.39 323.95,594.34 329.02,590.30 335.18,584.26"/>
    </edge>
    <edge id=":71_10" function="internal">
        <lane id=":71_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="24.15" shape="317.06,596.44 321.37,597.20 327.06,596.89 333.71,595.80 340.88,594.24"/>
    </edge>
    <edge id=":71_11" function="internal">
        <lane id=":71_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="2.60" shape="317.06,596.44 319.29,597.78"/>
    </edge>
    <edge id=":71_13" function="internal">
        <lane id=":71_13_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="16.38" shape="319.29,597.78 320.76,598.66 324.60,602.02 328.14,605.77 330.92,609.19"/>
    </edge>
    <edge id=":73_0" function="internal">
        <lane id=":73_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.58" length="9.36" shape="237.56,723.96 235.47,721.99 233.71,721.57 232.29,722.68 231.20,725.35"/>
    </edge>
    <edge id=":73_1" function="internal">
        <lane id=":73_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="24.67" shape="240.03,721.92 234.87,716.68 229.35,712.62 224.09,709.90 219.71,708.71"/>
    </edge>
    <edge id=":73_2" function="internal">
        <lane id=":73_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="28.29" shape="220.04,705.53 225.13,706.58 231.98,708.99 239.08,712.74 244.97,717.85"/>
    </edge>
    <edge id=":73_3" function="internal">
        <lane id=":73_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="24.19" shape="220.04,705.53 225.34,707.21 228.46,710.93 229.38,716.70 228.11,724.52"/>
    </edge>
    <edge id=":73_4" function="internal">
        <lane id=":73_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.02" length="15.98" shape="221.93,722.86 223.15,716.90 223.19,712.55 222.04,709.82 219.71,708.71"/>
    </edge>
    <edge id=":73_5" function="internal">
        <lane id=":73_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="25.74" shape="225.02,723.69 228.00,716.38 231.91,713.31 236.74,714.48 242.50,719.89"/>
    </edge>
    <edge id=":76_0" function="internal">
        <lane id=":76_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="28.47" shape="198.78,832.60 197.23,828.24 196.92,822.13 197.86,814.29 200.03,804.70"/>
        <lane id=":76_0_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="25.89" shape="201.49,830.91 200.24,827.15 200.10,821.66 201.06,814.45 203.12,805.53"/>
    </edge>
    <edge id=":76_2" function="internal">
        <lane id=":76_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="3.88" shape="201.49,830.91 200.79,827.22 200.83,827.10"/>
    </edge>
    <edge id=":76_8" function="internal">
        <lane id=":76_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="21.81" shape="200.83,827.10 202.61,822.50 206.97,816.76 213.87,809.99"/>
    </edge>
    <edge id=":76_3" function="internal">
        <lane id=":76_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="18.64" shape="216.00,812.38 210.97,817.30 207.78,821.47 206.44,824.88 206.93,827.53"/>
    </edge>
    <edge id=":76_4" function="internal">
        <lane id=":76_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.18" length="19.71" shape="216.00,812.38 211.14,814.68 206.51,813.91 203.40,810.66 203.12,805.53"/>
    </edge>
    <edge id=":76_5" function="internal">
        <lane id=":76_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.48" length="10.73" shape="209.31,807.18 208.69,810.74 209.24,812.40 210.97,812.15 213.87,809.99"/>
    </edge>
    <edge id=":76_6" function="internal">
        <lane id=":76_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="20.74" shape="209.31,807.18 207.46,814.79 206.45,820.72 206.27,824.96 206.93,827.53"/>
        <lane id=":76_6_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="23.31" shape="206.22,806.35 204.26,814.62 203.27,821.19 203.26,826.05 204.21,829.22"/>
    </edge>
    <edge id=":78_0" function="internal">
        <lane id=":78_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="20.43" shape="293.49,774.14 288.92,774.52 283.39,775.53 277.93,776.90 273.56,778.36"/>
    </edge>
    <edge id=":78_1" function="internal">
        <lane id=":78_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="19.22" shape="293.49,774.14 288.53,773.62 284.06,772.14 280.10,769.69 276.63,766.27"/>
    </edge>
    <edge id=":78_2" function="internal">
        <lane id=":78_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="15.16" shape="281.56,762.19 285.01,766.01 288.15,768.74 290.98,770.38 293.51,770.94"/>
    </edge>
    <edge id=":78_3" function="internal">
        <lane id=":78_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.27" length="18.77" shape="279.10,764.23 281.51,768.46 281.39,772.22 278.74,775.52 273.56,778.36"/>
    </edge>
    <edge id=":78_4" function="internal">
        <lane id=":78_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.95" length="9.09" shape="272.36,775.39 274.63,774.08 275.68,772.46 275.52,770.54 274.16,768.31"/>
    </edge>
    <edge id=":78_5" function="internal">
        <lane id=":78_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="21.67" shape="272.36,775.39 276.92,773.90 282.80,772.45 288.74,771.36 293.51,770.94"/>
    </edge>
    <edge id=":8_0" function="internal">
        <lane id=":8_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.65" length="9.26" shape="220.05,183.54 217.89,181.77 216.08,181.44 214.62,182.55 213.50,185.10"/>
    </edge>
    <edge id=":8_1" function="internal">
        <lane id=":8_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="23.69" shape="220.05,183.54 215.10,178.20 210.50,173.49 206.26,169.93 202.42,168.01"/>
    </edge>
    <edge id=":8_2" function="internal">
        <lane id=":8_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="24.07" shape="222.39,181.36 218.05,175.35 217.11,170.27 219.56,166.12 225.40,162.89"/>
    </edge>
    <edge id=":8_3" function="internal">
        <lane id=":8_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.14" length="10.35" shape="227.60,168.90 225.31,170.24 224.46,172.03 225.05,174.28 227.07,176.99"/>
    </edge>
    <edge id=":8_4" function="internal">
        <lane id=":8_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="22.31" shape="227.60,168.90 222.77,171.36 218.81,174.88 215.72,179.46 213.50,185.10"/>
        <lane id=":8_4_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="25.31" shape="226.50,165.90 220.98,168.70 216.46,172.68 212.94,177.86 210.43,184.21"/>
    </edge>
    <edge id=":8_6" function="internal">
        <lane id=":8_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="24.45" shape="226.50,165.90 219.46,167.85 212.76,168.71 206.91,168.68 202.42,168.01"/>
    </edge>
    <edge id=":8_7" function="internal">
        <lane id=":8_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="21.91" shape="203.22,164.91 207.23,165.13 212.05,164.15 217.73,162.30 224.30,159.89"/>
    </edge>
    <edge id=":8_8" function="internal">
        <lane id=":8_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="26.55" shape="203.22,164.91 208.03,166.29 214.40,168.67 221.15,172.19 227.07,176.99"/>
        <lane id=":8_8_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="26.55" shape="203.22,164.91 207.66,166.63 213.23,169.76 219.17,174.03 224.73,179.18"/>
    </edge>
    <edge id=":8_10" function="internal">
        <lane id=":8_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="23.49" shape="203.22,164.91 208.14,167.25 210.98,171.25 211.74,176.91 210.43,184.21"/>
    </edge>
    <edge id=":8_11" function="internal">
        <lane id=":8_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="15.96" shape="204.28,182.43 205.57,176.66 205.70,172.33 204.65,169.45 202.42,168.01"/>
    </edge>
    <edge id=":8_12" function="internal">
        <lane id=":8_12_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="31.32" shape="204.28,182.43 207.38,174.64 211.75,168.29 217.39,163.37 224.30,159.89"/>
        <lane id=":8_12_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="28.31" shape="207.35,183.32 210.16,176.25 214.10,170.49 219.18,166.04 225.40,162.89"/>
    </edge>
    <edge id=":8_14" function="internal">
        <lane id=":8_14_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="8.34" shape="207.35,183.32 210.33,176.54 211.07,175.98"/>
    </edge>
    <edge id=":8_15" function="internal">
        <lane id=":8_15_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="16.23" shape="211.07,175.98 214.21,173.59 219.01,174.47 224.73,179.18"/>
    </edge>
    <edge id=":81_0" function="internal">
        <lane id=":81_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.86" length="13.90" shape="271.30,943.06 268.84,940.14 266.04,938.74 262.91,938.85 259.45,940.48"/>
    </edge>
    <edge id=":81_1" function="internal">
        <lane id=":81_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="17.35" shape="271.30,943.06 262.13,928.34"/>
    </edge>
    <edge id=":81_2" function="internal">
        <lane id=":81_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.38" length="7.76" shape="271.30,943.06 269.02,938.13 269.23,935.81"/>
    </edge>
    <edge id=":81_12" function="internal">
        <lane id=":81_12_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.38" length="9.88" shape="269.23,935.81 269.32,934.75 272.17,932.92 277.59,932.63"/>
    </edge>
    <edge id=":81_3" function="internal">
        <lane id=":81_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.57" length="9.38" shape="277.36,935.82 274.48,935.97 272.96,936.95 272.80,938.75 274.01,941.37"/>
    </edge>
    <edge id=":81_4" function="internal">
        <lane id=":81_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="18.72" shape="277.36,935.82 273.05,936.01 268.10,936.99 263.31,938.54 259.45,940.48"/>
    </edge>
    <edge id=":81_5" function="internal">
        <lane id=":81_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="17.61" shape="277.36,935.82 272.25,935.05 268.01,933.55 264.64,931.31 262.13,928.34"/>
    </edge>
    <edge id=":81_6" function="internal">
        <lane id=":81_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="13.09" shape="267.56,924.96 269.88,928.16 272.33,930.51 274.90,932.00 277.59,932.63"/>
    </edge>
    <edge id=":81_7" function="internal">
        <lane id=":81_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="17.70" shape="267.56,924.96 270.16,930.08 271.54,934.38 272.54,938.07 274.01,941.37"/>
    </edge>
    <edge id=":81_8" function="internal">
        <lane id=":81_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="3.66" shape="264.84,926.65 266.14,930.07"/>
    </edge>
    <edge id=":81_13" function="internal">
        <lane id=":81_13_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="13.06" shape="266.14,930.07 266.21,930.25 265.77,933.76 263.51,937.17 259.45,940.48"/>
    </edge>
    <edge id=":81_9" function="internal">
        <lane id=":81_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.56" length="9.03" shape="257.69,937.80 259.55,936.17 260.45,934.33 260.40,932.29 259.41,930.03"/>
    </edge>
    <edge id=":81_10" function="internal">
        <lane id=":81_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="20.75" shape="257.69,937.80 261.87,935.78 267.34,934.05 272.97,932.90 277.59,932.63"/>
    </edge>
    <edge id=":81_11" function="internal">
        <lane id=":81_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="19.15" shape="257.69,937.80 262.47,935.56 266.78,935.41 270.63,937.35 274.01,941.37"/>
    </edge>
    <edge id=":86_0" function="internal">
        <lane id=":86_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="21.18" shape="331.34,1024.33 326.76,1023.19 321.01,1022.01 315.21,1021.04 310.53,1020.48"/>
    </edge>
    <edge id=":86_1" function="internal">
        <lane id=":86_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="24.13" shape="331.34,1024.33 326.76,1022.00 321.19,1017.93 316.02,1013.32 312.66,1009.40"/>
    </edge>
    <edge id=":86_2" function="internal">
        <lane id=":86_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="19.98" shape="331.34,1024.33 326.14,1021.98 323.35,1018.66 322.97,1014.37 324.99,1009.12"/>
    </edge>
    <edge id=":86_3" function="internal">
        <lane id=":86_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.60" length="10.95" shape="330.57,1012.25 329.13,1015.56 328.93,1018.16 329.96,1020.06 332.23,1021.26"/>
    </edge>
    <edge id=":86_4" function="internal">
        <lane id=":86_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="22.90" shape="330.57,1012.25 327.36,1016.25 322.95,1018.96 317.34,1020.37 310.53,1020.48"/>
    </edge>
    <edge id=":86_5" function="internal">
        <lane id=":86_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.15" length="20.40" shape="327.78,1010.68 324.29,1015.13 320.60,1016.41 316.73,1014.49 312.66,1009.40"/>
    </edge>
    <edge id=":86_6" function="internal">
        <lane id=":86_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.69" length="9.22" shape="315.37,1007.71 317.13,1009.83 318.85,1010.51 320.54,1009.75 322.20,1007.55"/>
    </edge>
    <edge id=":86_7" function="internal">
        <lane id=":86_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="21.86" shape="315.37,1007.71 318.45,1011.42 322.99,1015.55 327.94,1019.15 332.23,1021.26"/>
    </edge>
    <edge id=":86_8" function="internal">
        <lane id=":86_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.73" length="19.53" shape="315.37,1007.71 318.28,1013.66 318.45,1017.77 315.87,1020.04 310.53,1020.48"/>
    </edge>
    <edge id=":86_9" function="internal">
        <lane id=":86_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.04" length="11.33" shape="310.77,1017.28 313.56,1016.99 314.80,1015.57 314.50,1013.04 312.66,1009.40"/>
    </edge>
    <edge id=":86_10" function="internal">
        <lane id=":86_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="17.38" shape="310.77,1017.28 315.13,1017.03 318.95,1015.58 322.24,1012.94 324.99,1009.12"/>
    </edge>
    <edge id=":86_11" function="internal">
        <lane id=":86_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="21.85" shape="310.77,1017.28 315.55,1017.86 321.57,1018.88 327.55,1020.10 332.23,1021.26"/>
    </edge>
    <edge id=":90_0" function="internal">
        <lane id=":90_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="18.44" shape="376.86,2.51 374.24,3.13 371.72,5.72 369.29,10.30 366.94,16.85"/>
    </edge>
    <edge id=":90_1" function="internal">
        <lane id=":90_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="20.83" shape="376.86,2.51 372.97,2.60 368.59,3.85 363.54,6.20 357.62,9.57"/>
    </edge>
    <edge id=":90_2" function="internal">
        <lane id=":90_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="23.86" shape="354.32,4.09 360.82,1.07 367.16,-0.48 372.82,-0.93 377.30,-0.66"/>
    </edge>
    <edge id=":90_3" function="internal">
        <lane id=":90_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.42" length="2.86" shape="355.97,6.83 358.73,6.09"/>
    </edge>
    <edge id=":90_6" function="internal">
        <lane id=":90_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.42" length="16.89" shape="358.73,6.09 361.00,5.49 365.01,7.28 367.24,11.35 366.94,16.85"/>
    </edge>
    <edge id=":90_4" function="internal">
        <lane id=":90_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.46" length="9.92" shape="363.88,15.91 364.49,12.76 363.92,11.11 362.18,10.96 359.27,12.31"/>
    </edge>
    <edge id=":90_5" function="internal">
        <lane id=":90_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="22.88" shape="363.88,15.91 366.74,8.25 369.93,2.93 373.45,-0.04 377.30,-0.66"/>
    </edge>
    <edge id=":93_0" function="internal">
        <lane id=":93_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.03" length="10.55" shape="448.42,168.54 446.62,166.49 444.74,166.09 442.76,167.34 440.69,170.24"/>
    </edge>
    <edge id=":93_1" function="internal">
        <lane id=":93_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="16.30" shape="448.42,168.54 446.46,165.51 444.10,162.85 440.82,160.55 436.06,158.64"/>
    </edge>
    <edge id=":93_2" function="internal">
        <lane id=":93_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.19" length="18.37" shape="448.42,168.54 446.58,163.99 447.12,160.29 450.03,157.43 455.31,155.41"/>
    </edge>
    <edge id=":93_3" function="internal">
        <lane id=":93_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.73" length="11.97" shape="456.08,158.52 452.51,159.85 450.50,161.68 450.04,164.03 451.15,166.87"/>
    </edge>
    <edge id=":93_4" function="internal">
        <lane id=":93_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="19.89" shape="456.08,158.52 451.31,160.19 447.16,162.70 443.62,166.06 440.69,170.24"/>
    </edge>
    <edge id=":93_5" function="internal">
        <lane id=":93_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="20.33" shape="456.08,158.52 452.25,159.45 447.84,160.12 442.54,160.01 436.06,158.64"/>
    </edge>
    <edge id=":93_6" function="internal">
        <lane id=":93_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="17.85" shape="437.91,152.51 443.51,154.21 447.96,155.37 451.73,155.83 455.31,155.41"/>
    </edge>
    <edge id=":93_7" function="internal">
        <lane id=":93_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="3.87" shape="436.98,155.58 440.56,157.05"/>
    </edge>
    <edge id=":93_8" function="internal">
        <lane id=":93_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="2.77" shape="436.98,155.58 439.45,156.83"/>
    </edge>
    <edge id=":93_12" function="internal">
        <lane id=":93_12_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="14.74" shape="440.56,157.05 442.49,157.85 446.35,160.61 449.06,163.68 451.15,166.87"/>
    </edge>
    <edge id=":93_13" function="internal">
        <lane id=":93_13_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="15.43" shape="439.45,156.83 441.07,157.66 443.05,160.80 442.92,164.99 440.69,170.24"/>
    </edge>
    <edge id=":93_9" function="internal">
        <lane id=":93_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.08" length="9.07" shape="437.91,168.66 438.85,166.27 438.70,164.31 437.46,162.79 435.13,161.70"/>
    </edge>
    <edge id=":93_10" function="internal">
        <lane id=":93_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="22.49" shape="437.91,168.66 441.22,163.93 445.22,160.14 449.92,157.31 455.31,155.41"/>
    </edge>
    <edge id=":93_11" function="internal">
        <lane id=":93_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.67" length="17.99" shape="437.91,168.66 441.33,163.98 444.68,162.13 447.95,163.09 451.15,166.87"/>
    </edge>
    <edge id=":95_0" function="internal">
        <lane id=":95_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.71" length="11.84" shape="409.86,239.87 407.43,240.64 405.66,242.40 404.55,245.18 404.09,248.95"/>
    </edge>
    <edge id=":95_1" function="internal">
        <lane id=":95_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="21.61" shape="409.86,239.87 405.13,240.55 399.22,241.69 393.34,243.02 388.72,244.26"/>
    </edge>
    <edge id=":95_2" function="internal">
        <lane id=":95_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.38" length="17.51" shape="409.86,239.87 404.50,239.71 401.60,237.95 401.18,234.59 403.22,229.63"/>
    </edge>
    <edge id=":95_3" function="internal">
        <lane id=":95_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.58" length="9.36" shape="406.00,231.21 404.91,233.86 405.14,235.66 406.68,236.60 409.55,236.68"/>
    </edge>
    <edge id=":95_4" function="internal">
        <lane id=":95_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="18.60" shape="406.00,231.21 404.20,234.51 402.62,238.22 401.46,242.83 400.90,248.85"/>
    </edge>
    <edge id=":95_5" function="internal">
        <lane id=":95_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="5.75" shape="406.00,231.21 402.93,234.88 402.19,235.50"/>
    </edge>
    <edge id=":95_12" function="internal">
        <lane id=":95_12_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="16.15" shape="402.19,235.50 398.23,238.81 393.09,242.21 388.72,244.26"/>
    </edge>
    <edge id=":95_6" function="internal">
        <lane id=":95_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="19.56" shape="387.79,241.20 391.87,239.38 396.37,236.49 400.44,233.06 403.22,229.63"/>
    </edge>
    <edge id=":95_7" function="internal">
        <lane id=":95_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="22.24" shape="387.79,241.20 392.51,239.94 398.60,238.57 404.72,237.39 409.55,236.68"/>
    </edge>
    <edge id=":95_8" function="internal">
        <lane id=":95_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.25" length="18.92" shape="387.79,241.20 393.65,240.13 397.79,241.05 400.21,243.96 400.90,248.85"/>
    </edge>
    <edge id=":95_9" function="internal">
        <lane id=":95_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.92" length="9.10" shape="394.50,248.66 394.21,246.05 393.15,244.45 391.32,243.85 388.72,244.26"/>
    </edge>
    <edge id=":95_10" function="internal">
        <lane id=":95_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="21.31" shape="394.50,248.66 395.64,242.08 398.04,237.03 400.86,233.03 403.22,229.63"/>
    </edge>
    <edge id=":95_11" function="internal">
        <lane id=":95_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="5.45" shape="397.70,248.76 398.56,243.89 398.83,243.46"/>
    </edge>
    <edge id=":95_13" function="internal">
        <lane id=":95_13_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="13.35" shape="398.83,243.46 400.82,240.26 404.49,237.86 409.55,236.68"/>
    </edge>

    <edge id="-10" from="8" to="2" name="Ulmengasse" priority="3" type="highway.residential" shape="213.14,169.09 147.42,152.32 80.37,162.53">
        <lane id="-10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="117.76" shape="202.42,168.01 147.34,153.95 87.12,163.12"/>
    </edge>
    <edge id="-101" from="100" to="63" name="Weidenring" priority="11" type="highway.secondary">
        <lane id="-101_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="74.41" shape="397.58,378.63 323.25,382.27"/>
        <lane id="-101_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="74.41" shape="397.42,375.44 323.09,379.07"/>
    </edge>
    <edge id="-104" from="102" to="71" name="Lindenring" priority="3" type="highway.residential" shape="388.67,504.05 363.02,557.35 322.19,600.23">
        <lane id="-104_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="82.79" shape="383.37,518.76 364.35,558.27 337.50,586.47"/>
    </edge>
    <edge id="-106" from="105" to="71" name="Ulmengasse" priority="11" type="highway.secondary">
        <lane id="-106_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="48.67" shape="389.74,589.45 342.33,600.47"/>
        <lane id="-106_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="48.67" shape="389.02,586.33 341.61,597.36"/>
    </edge>
    <edge id="-108" from="107" to="71" name="Nelkenweg" priority="3" type="highway.residential">
        <lane id="-108_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="85.58" shape="379.73,679.55 328.36,611.11"/>
    </edge>
    <edge id="-109" from="78" to="73" name="Lindenweg" priority="11" type="highway.secondary">
        <lane id="-109_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="57.50" shape="274.16,768.31 237.56,723.96"/>
        <lane id="-109_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="57.50" shape="276.63,766.27 240.03,721.92"/>
    </edge>
    <edge id="-111" from="110" to="78" name="Nelkenstrasse" priority="10" type="highway.tertiary">
        <lane id="-111_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="118.59" shape="412.07,774.84 293.49,774.14"/>
    </edge>
    <edge id="-112" from="86" to="81" name="Weidenring" priority="3" type="highway.residential">
        <lane id="-112_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="78.17" shape="312.66,1009.40 271.30,943.06"/>
    </edge>
    <edge id="-114" from="113" to="81" name="Buchenring" priority="3" type="highway.residential">
        <lane id="-114_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="75.48" shape="352.64,941.28 277.36,935.82"/>
    </edge>
    <edge id="-115" from="113" to="86" name="Tannengasse" priority="11" type="highway.secondary">
        <lane id="-115_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="67.83" shape="363.78,953.10 330.57,1012.25"/>
        <lane id="-115_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="67.83" shape="360.99,951.54 327.78,1010.68"/>
    </edge>
    <edge id="-117" from="116" to="86" name="Rosenweg" priority="3" type="highway.residential">
        <lane id="-117_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="87.30" shape="415.16,1048.73 331.34,1024.33"/>
    </edge>
    <edge id="-12" from="11" to="6" name="Kiefernallee" priority="3" type="highway.residential">
        <lane id="-12_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="128.18" shape="111.73,340.92 33.89,239.08"/>
    </edge>
    <edge id="-120" from="118" to="90" name="Buchenweg" priority="3" type="highway.residential" shape="505.72,20.30 438.18,9.39 370.41,0.00">
        <lane id="-120_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="129.79" shape="505.19,21.83 437.94,10.97 376.86,2.51"/>
    </edge>
    <edge id="-121" from="95" to="93" name="Buchenweg" priority="10" type="highway.tertiary">
        <lane id="-121_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="70.14" shape="403.22,229.63 437.91,168.66"/>
    </edge>
    <edge id="-123" from="122" to="93" name="Pappelweg" priority="10" type="highway.tertiary">
        <lane id="-123_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="97.71" shape="550.94,135.06 456.08,158.52"/>
    </edge>
    <edge id="-126" from="124" to="93" name="Kiefernallee" priority="3" type="highway.residential" shape="510.05,228.50 470.05,201.04 444.88,159.64">
        <lane id="-126_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="75.43" shape="498.60,222.58 468.86,202.16 448.42,168.54"/>
    </edge>
    <edge id="-128" from="100" to="95" name="Nelkenweg" priority="11" type="highway.secondary" shape="409.19,373.26 397.57,306.75 399.58,239.26">
        <lane id="-128_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="114.89" shape="402.53,363.01 392.76,307.10 394.50,248.66"/>
        <lane id="-128_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="114.89" shape="405.68,362.46 395.97,306.87 397.70,248.76"/>
    </edge>
    <edge id="-129" from="124" to="95" name="Lindenweg" priority="10" type="highway.tertiary">
        <lane id="-129_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="88.04" shape="497.48,231.33 409.86,239.87"/>
    </edge>
    <edge id="-130" from="102" to="100" name="Tannenallee" priority="11" type="highway.secondary">
        <lane id="-130_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="103.71" shape="385.83,491.16 401.91,388.71"/>
        <lane id="-130_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="103.71" shape="388.99,491.66 405.07,389.20"/>
    </edge>
    <edge id="-133" from="131" to="100" name="Eschenring" priority="11" type="highway.secondary" shape="471.93,464.12 449.49,412.56 409.19,373.26">
        <lane id="-133_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="83.62" shape="463.04,455.72 445.46,415.34 417.57,388.14"/>
        <lane id="-133_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="83.62" shape="465.97,454.44 448.15,413.49 419.81,385.85"/>
    </edge>
    <edge id="-134" from="105" to="102" name="Fichtenstrasse" priority="3" type="highway.residential">
        <lane id="-134_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="54.02" shape="395.12,572.80 388.83,519.15"/>
    </edge>
    <edge id="-135" from="131" to="102" name="Erlengasse" priority="10" type="highway.tertiary">
        <lane id="-135_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="68.08" shape="463.35,470.01 401.96,499.45"/>
    </edge>
    <edge id="-136" from="107" to="105" name="Erlengasse" priority="10" type="highway.tertiary">
        <lane id="-136_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="82.13" shape="387.92,676.03 395.24,594.23"/>
    </edge>
    <edge id="-139" from="137" to="105" name="Eschenstrasse" priority="3" type="highway.residential" shape="466.63,663.54 434.37,621.31 397.88,582.63">
        <lane id="-139_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="86.49" shape="460.17,657.72 433.15,622.35 404.34,591.81"/>
    </edge>
    <edge id="-141" from="110" to="107" name="Kastanienring" priority="10" type="highway.tertiary" shape="420.56,773.29 406.11,730.26 388.42,688.46">
        <lane id="-141_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="67.43" shape="414.04,758.90 404.61,730.83 389.87,696.00"/>
    </edge>
    <edge id="-142" from="137" to="107" name="Eschenring" priority="3" type="highway.residential">
        <lane id="-142_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="60.18" shape="454.64,669.04 397.30,687.31"/>
    </edge>
    <edge id="-144" from="137" to="110" name="Erlenstrasse" priority="10" type="highway.tertiary" shape="466.63,663.54 433.13,714.06 420.56,773.29">
        <lane id="-144_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="91.75" shape="460.73,675.34 434.63,714.69 425.39,758.25"/>
    </edge>
    <edge id="-146" from="145" to="110" name="Weidenstrasse" priority="3" type="highway.residential">
        <lane id="-146_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="75.84" shape="498.54,800.88 426.57,776.97"/>
    </edge>
    <edge id="-147" from="116" to="113" name="Tannengasse" priority="3" type="highway.residential">
        <lane id="-147_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="96.56" shape="417.73,1037.32 370.49,953.10"/>
    </edge>
    <edge id="-149" from="148" to="113" name="Eschenweg" priority="3" type="highway.residential">
        <lane id="-149_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="56.05" shape="428.45,928.09 373.75,940.34"/>
    </edge>
    <edge id="-15" from="13" to="11" name="Erlengasse" priority="3" type="highway.residential" shape="43.05,430.64 87.44,395.21 119.42,348.34">
        <lane id="-15_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="94.55" shape="51.58,421.78 86.25,394.11 114.54,352.65"/>
    </edge>
    <edge id="-151" from="148" to="116" name="Kastanienallee" priority="11" type="highway.secondary" shape="438.65,924.17 445.44,988.50 426.96,1050.50">
        <lane id="-151_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="81.22" shape="447.07,958.26 450.31,988.95 435.75,1037.82"/>
        <lane id="-151_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="81.22" shape="443.89,958.59 447.06,988.65 432.68,1036.91"/>
    </edge>
    <edge id="-154" from="152" to="116" name="Ulmenring" priority="3" type="highway.residential" shape="508.05,1042.65 467.24,1043.88 426.96,1050.50">
        <lane id="-154_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="58.57" shape="497.91,1044.56 467.39,1045.48 439.72,1050.02"/>
    </edge>
    <edge id="-157" from="155" to="118" name="Eichenweg" priority="3" type="highway.residential" shape="615.15,36.23 561.72,19.42 505.72,20.30">
        <lane id="-157_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="103.34" shape="607.16,35.39 561.49,21.02 506.03,21.90"/>
    </edge>
    <edge id="-159" from="124" to="122" name="Rosenallee" priority="10" type="highway.tertiary" shape="510.05,228.50 526.26,173.27 564.39,130.09">
        <lane id="-159_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="93.21" shape="510.88,219.98 524.83,172.48 553.76,139.71"/>
    </edge>
    <edge id="-160" from="155" to="122" name="Buchenallee" priority="3" type="highway.residential">
        <lane id="-160_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="93.41" shape="612.81,43.92 568.37,126.09"/>
    </edge>
    <edge id="-162" from="161" to="124" name="Ulmenweg" priority="3" type="highway.residential">
        <lane id="-162_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="93.46" shape="608.64,250.22 517.06,231.56"/>
    </edge>
    <edge id="-164" from="131" to="163" name="Fichtenring" priority="3" type="highway.residential">
        <lane id="-164_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="124.95" shape="478.60,452.70 554.16,353.19"/>
    </edge>
    <edge id="-166" from="165" to="163" name="Tannenstrasse" priority="3" type="highway.residential">
        <lane id="-166_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="69.83" shape="640.19,353.08 570.46,349.13"/>
    </edge>
    <edge id="-168" from="167" to="163" name="Ulmenring" priority="10" type="highway.tertiary">
        <lane id="-168_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="113.76" shape="617.54,456.69 564.03,356.29"/>
    </edge>
    <edge id="-170" from="169" to="131" name="Kastanienstrasse" priority="10" type="highway.tertiary">
        <lane id="-170_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="108.61" shape="536.93,559.39 474.48,470.53"/>
    </edge>
    <edge id="-172" from="167" to="169" name="Buchenstrasse" priority="11" type="highway.secondary" shape="623.44,464.36 590.98,521.23 544.59,567.51">
        <lane id="-172_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="95.64" shape="617.38,484.66 594.83,524.17 559.03,559.89"/>
        <lane id="-172_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="95.64" shape="614.60,483.07 592.26,522.21 556.77,557.62"/>
    </edge>
    <edge id="-175" from="173" to="169" name="Pappelring" priority="10" type="highway.tertiary" shape="626.34,563.29 585.50,566.02 544.59,567.51">
        <lane id="-175_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="51.89" shape="613.31,565.76 585.58,567.62 561.50,568.50"/>
    </edge>
    <edge id="-178" from="176" to="137" name="Ahornring" priority="3" type="highway.residential" shape="566.05,716.89 515.55,691.69 466.63,663.54">
        <lane id="-178_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="95.09" shape="555.60,713.47 514.79,693.10 471.90,668.42"/>
    </edge>
    <edge id="-179" from="176" to="145" name="Ahornallee" priority="11" type="highway.secondary">
        <lane id="-179_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="79.77" shape="564.49,727.78 519.86,793.90"/>
        <lane id="-179_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="79.77" shape="561.84,725.99 517.21,792.11"/>
    </edge>
    <edge id="-18" from="16" to="11" name="Tannengasse" priority="11" type="highway.secondary" shape="186.41,261.36 162.38,312.10 119.42,348.34">
        <lane id="-18_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="82.21" shape="183.97,277.72 166.27,315.10 134.52,341.88"/>
        <lane id="-18_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="82.21" shape="181.08,276.35 163.68,313.10 132.46,339.44"/>
    </edge>
    <edge id="-181" from="180" to="145" name="Rosenstrasse" priority="10" type="highway.tertiary">
        <lane id="-181_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="111.95" shape="634.77,790.81 523.42,802.47"/>
    </edge>
    <edge id="-184" from="182" to="145" name="Rosenweg" priority="11" type="highway.secondary" shape="567.26,914.47 531.05,861.97 508.30,802.44">
        <lane id="-184_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="107.81" shape="556.81,907.78 526.77,864.22 507.04,812.58"/>
        <lane id="-184_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="107.81" shape="559.45,905.96 529.62,862.72 510.03,811.44"/>
    </edge>
    <edge id="-186" from="152" to="148" name="Tannenstrasse" priority="10" type="highway.tertiary" shape="508.05,1042.65 466.33,987.49 438.65,924.17">
        <lane id="-186_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="93.17" shape="500.62,1035.48 464.94,988.30 451.31,957.13"/>
    </edge>
    <edge id="-187" from="182" to="148" name="Lindenallee" priority="10" type="highway.tertiary">
        <lane id="-187_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="107.18" shape="554.14,917.06 447.26,925.13"/>
    </edge>
    <edge id="-190" from="188" to="152" name="Nelkenring" priority="3" type="highway.residential" shape="637.72,1029.21 573.50,1041.94 508.05,1042.65">
        <lane id="-190_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="117.01" shape="629.60,1032.45 573.67,1043.54 513.68,1044.19"/>
    </edge>
    <edge id="-192" from="191" to="155" name="Lindengasse" priority="10" type="highway.tertiary">
        <lane id="-192_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="95.09" shape="712.33,66.15 621.02,39.60"/>
    </edge>
    <edge id="-194" from="161" to="193" name="Lindenstrasse" priority="3" type="highway.residential">
        <lane id="-194_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="87.59" shape="622.58,241.64 672.70,169.81"/>
    </edge>
    <edge id="-195" from="191" to="193" name="Eichengasse" priority="3" type="highway.residential">
        <lane id="-195_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="83.86" shape="717.85,76.14 685.46,153.49"/>
    </edge>
    <edge id="-197" from="196" to="193" name="Eichengasse" priority="10" type="highway.tertiary">
        <lane id="-197_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="83.43" shape="772.65,150.42 690.02,162.00"/>
    </edge>
    <edge id="-199" from="198" to="193" name="Buchenallee" priority="10" type="highway.tertiary">
        <lane id="-199_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="77.21" shape="700.91,247.47 681.48,172.74"/>
    </edge>
    <edge id="-200" from="165" to="161" name="Tannenweg" priority="11" type="highway.secondary">
        <lane id="-200_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="84.98" shape="643.99,342.10 616.94,261.55"/>
        <lane id="-200_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="84.98" shape="647.02,341.09 619.97,260.53"/>
    </edge>
    <edge id="-201" from="198" to="161" name="Buchenring" priority="3" type="highway.residential">
        <lane id="-201_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="65.85" shape="696.12,256.32 630.36,252.81"/>
    </edge>
    <edge id="-203" from="198" to="165" name="Kiefernring" priority="3" type="highway.residential" shape="704.57,255.17 686.13,307.75 652.43,352.17">
        <lane id="-203_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="84.11" shape="701.47,268.86 687.56,308.52 662.12,342.05"/>
    </edge>
    <edge id="-205" from="204" to="165" name="Eschenallee" priority="3" type="highway.residential">
        <lane id="-205_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="62.89" shape="725.34,356.62 662.50,354.17"/>
    </edge>
    <edge id="-206" from="173" to="167" name="Eichengasse" priority="3" type="highway.residential">
        <lane id="-206_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="65.44" shape="624.39,551.34 622.47,485.93"/>
    </edge>
    <edge id="-209" from="207" to="167" name="Buchenallee" priority="3" type="highway.residential" shape="686.42,471.16 655.59,461.64 623.44,464.36">
        <lane id="-209_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="49.26" shape="678.66,470.44 655.42,463.26 630.58,465.36"/>
    </edge>
    <edge id="-21" from="19" to="11" name="Pappelstrasse" priority="10" type="highway.tertiary" shape="211.03,342.67 165.53,350.27 119.42,348.34">
        <lane id="-21_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="65.03" shape="200.80,346.00 165.63,351.88 136.29,350.65"/>
    </edge>
    <edge id="-211" from="207" to="173" name="Fichtenallee" priority="10" type="highway.tertiary" shape="686.42,471.16 663.53,521.86 626.34,563.29">
        <lane id="-211_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="91.77" shape="684.74,478.77 664.89,522.74 635.81,555.13"/>
    </edge>
    <edge id="-213" from="212" to="173" name="Ulmenstrasse" priority="11" type="highway.secondary">
        <lane id="-213_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="99.57" shape="729.24,602.12 634.64,571.07"/>
        <lane id="-213_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="99.57" shape="730.24,599.08 635.64,568.03"/>
    </edge>
    <edge id="-215" from="180" to="176" name="Ahornstrasse" priority="11" type="highway.secondary" shape="648.01,787.82 614.29,744.01 566.05,716.89">
        <lane id="-215_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="87.72" shape="637.07,781.48 611.08,747.71 572.33,725.92"/>
        <lane id="-215_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="87.72" shape="639.61,779.53 613.22,745.24 573.89,723.14"/>
    </edge>
    <edge id="-217" from="216" to="180" name="Ulmenstrasse" priority="3" type="highway.residential">
        <lane id="-217_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="78.65" shape="716.73,730.88 657.08,782.14"/>
    </edge>
    <edge id="-218" from="188" to="182" name="Weidengasse" priority="3" type="highway.residential">
        <lane id="-218_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="113.72" shape="631.68,1022.44 572.17,925.53"/>
    </edge>
    <edge id="-221" from="219" to="182" name="Pappelweg" priority="3" type="highway.residential" shape="691.02,951.44 629.72,931.01 567.26,914.47">
        <lane id="-221_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="106.92" shape="680.83,949.73 629.26,932.54 578.45,919.09"/>
    </edge>
    <edge id="-222" from="219" to="188" name="Tannenweg" priority="3" type="highway.residential">
        <lane id="-222_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="75.98" shape="687.45,959.48 644.50,1022.15"/>
    </edge>
    <edge id="-224" from="223" to="188" name="Weidenallee" priority="10" type="highway.tertiary">
        <lane id="-224_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="91.75" shape="738.84,1036.87 647.26,1031.38"/>
    </edge>
    <edge id="-225" from="196" to="191" name="Weidenweg" priority="3" type="highway.residential">
        <lane id="-225_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="80.64" shape="773.55,139.34 724.58,75.27"/>
    </edge>
    <edge id="-227" from="226" to="191" name="Birkenallee" priority="3" type="highway.residential">
        <lane id="-227_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="62.36" shape="789.23,49.97 728.96,66.01"/>
    </edge>
    <edge id="-228" from="226" to="196" name="Buchenring" priority="3" type="highway.residential">
        <lane id="-228_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="78.55" shape="797.09,58.74 785.14,136.38"/>
    </edge>
    <edge id="-230" from="229" to="196" name="Pappelring" priority="10" type="highway.tertiary">
        <lane id="-230_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="60.18" shape="849.75,137.86 790.38,147.72"/>
    </edge>
    <edge id="-231" from="204" to="198" name="Lindenstrasse" priority="10" type="highway.tertiary">
        <lane id="-231_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="81.24" shape="729.83,346.95 706.96,269.00"/>
    </edge>
    <edge id="-232" from="207" to="204" name="Ahornallee" priority="10" type="highway.tertiary">
        <lane id="-232_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="108.20" shape="688.13,462.78 729.23,362.69"/>
    </edge>
    <edge id="-235" from="233" to="204" name="Pappelweg" priority="10" type="highway.tertiary" shape="817.73,286.54 773.39,317.97 733.97,355.36">
        <lane id="-235_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="91.06" shape="812.00,292.56 774.41,319.21 741.77,350.17"/>
    </edge>
    <edge id="-238" from="236" to="207" name="Nelkenweg" priority="3" type="highway.residential" shape="813.05,464.51 750.16,476.02 686.42,471.16">
        <lane id="-238_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="109.18" shape="802.82,468.01 750.24,477.63 694.68,473.39"/>
    </edge>
    <edge id="-24" from="22" to="13" name="Tannengasse" priority="11" type="highway.secondary" shape="125.50,495.63 89.36,456.73 43.05,430.64">
        <lane id="-24_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="91.69" shape="119.58,496.31 86.35,460.54 49.44,439.75"/>
        <lane id="-24_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="91.69" shape="121.93,494.14 88.36,458.00 51.01,436.96"/>
    </edge>
    <edge id="-240" from="216" to="212" name="Weidenallee" priority="11" type="highway.secondary" shape="723.51,722.95 735.85,662.22 739.20,600.34">
        <lane id="-240_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="106.83" shape="720.35,714.41 731.08,661.61 733.93,608.97"/>
        <lane id="-240_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="106.83" shape="723.48,715.04 734.26,662.02 737.12,609.14"/>
    </edge>
    <edge id="-241" from="236" to="212" name="Weidenring" priority="3" type="highway.residential">
        <lane id="-241_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="133.99" shape="809.35,474.67 745.34,592.39"/>
    </edge>
    <edge id="-243" from="242" to="212" name="Pappelring" priority="3" type="highway.residential">
        <lane id="-243_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="133.78" shape="883.04,595.96 749.38,601.52"/>
    </edge>
    <edge id="-245" from="244" to="216" name="Eichenstrasse" priority="3" type="highway.residential">
        <lane id="-245_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="90.13" shape="755.48,816.97 725.09,732.12"/>
    </edge>
    <edge id="-248" from="246" to="216" name="Pappelgasse" priority="3" type="highway.residential" shape="788.86,729.92 756.15,726.81 723.51,722.95">
        <lane id="-248_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="46.79" shape="780.46,730.73 755.98,728.40 733.94,725.79"/>
    </edge>
    <edge id="-250" from="246" to="244" name="Kiefernstrasse" priority="3" type="highway.residential" shape="788.86,729.92 768.79,779.84 763.04,833.33">
        <lane id="-250_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="77.11" shape="785.83,741.74 770.36,780.23 766.55,815.65"/>
    </edge>
    <edge id="-253" from="251" to="244" name="Rosenring" priority="3" type="highway.residential" shape="829.25,833.85 796.17,830.19 763.04,833.33">
        <lane id="-253_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="49.03" shape="819.85,834.42 796.16,831.80 771.08,834.18"/>
    </edge>
    <edge id="-256" from="254" to="244" name="Nelkengasse" priority="3" type="highway.residential" shape="775.36,919.58 767.14,876.75 763.04,833.33">
        <lane id="-256_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="68.06" shape="771.50,907.98 765.55,876.98 762.12,840.65"/>
    </edge>
    <edge id="-257" from="223" to="219" name="Fichtenweg" priority="3" type="highway.residential">
        <lane id="-257_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="80.76" shape="742.16,1028.12 696.19,961.72"/>
    </edge>
    <edge id="-258" from="254" to="219" name="Birkengasse" priority="11" type="highway.secondary">
        <lane id="-258_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="75.12" shape="771.31,926.24 701.04,952.79"/>
        <lane id="-258_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="75.12" shape="770.18,923.25 699.91,949.79"/>
    </edge>
    <edge id="-260" from="259" to="223" name="Eichengasse" priority="3" type="highway.residential">
        <lane id="-260_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="70.91" shape="821.45,1060.45 753.87,1038.98"/>
    </edge>
    <edge id="-262" from="229" to="226" name="Kiefernstrasse" priority="10" type="highway.tertiary" shape="858.62,134.76 826.32,91.62 797.41,46.13">
        <lane id="-262_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="86.13" shape="851.79,128.30 825.00,92.53 802.77,57.55"/>
    </edge>
    <edge id="-264" from="263" to="226" name="Kiefernring" priority="3" type="highway.residential">
        <lane id="-264_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="112.13" shape="916.83,81.34 808.88,51.01"/>
    </edge>
    <edge id="-265" from="263" to="229" name="Kastanienweg" priority="10" type="highway.tertiary">
        <lane id="-265_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="68.14" shape="919.62,90.47 865.34,131.67"/>
    </edge>
    <edge id="-268" from="266" to="233" name="Ahornweg" priority="3" type="highway.residential" shape="855.25,396.79 838.18,341.10 817.73,286.54">
        <lane id="-268_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="103.50" shape="852.33,392.71 836.66,341.62 819.09,294.74"/>
    </edge>
    <edge id="-27" from="26" to="25" name="Kastanienring" priority="3" type="highway.residential">
        <lane id="-27_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="130.44" shape="24.43,690.42 99.72,583.90"/>
    </edge>
    <edge id="-270" from="269" to="233" name="Weidenweg" priority="3" type="highway.residential">
        <lane id="-270_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="103.01" shape="925.51,261.64 825.49,286.28"/>
    </edge>
    <edge id="-271" from="236" to="266" name="Rosenring" priority="3" type="highway.residential">
        <lane id="-271_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="67.85" shape="815.12,458.16 851.01,400.57"/>
    </edge>
    <edge id="-274" from="272" to="266" name="Rosenweg" priority="3" type="highway.residential" shape="971.77,412.08 912.33,413.42 855.25,396.79">
        <lane id="-274_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="103.90" shape="961.76,413.91 912.12,415.03 860.04,399.85"/>
    </edge>
    <edge id="-277" from="275" to="236" name="Pappelweg" priority="10" type="highway.tertiary" shape="899.98,522.85 850.10,503.18 813.05,464.51">
        <lane id="-277_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="89.75" shape="890.33,520.76 849.19,504.54 817.69,471.67"/>
    </edge>
    <edge id="-278" from="275" to="242" name="Ulmengasse" priority="11" type="highway.secondary">
        <lane id="-278_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="53.53" shape="903.77,533.37 898.52,586.65"/>
        <lane id="-278_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="53.53" shape="900.58,533.06 895.34,586.33"/>
    </edge>
    <edge id="-28" from="22" to="25" name="Tannenring" priority="3" type="highway.residential">
        <lane id="-28_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="60.61" shape="124.91,505.31 111.32,564.37"/>
    </edge>
    <edge id="-280" from="279" to="242" name="Lindenallee" priority="3" type="highway.residential">
        <lane id="-280_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="74.92" shape="978.62,595.98 903.70,595.60"/>
    </edge>
    <edge id="-282" from="281" to="242" name="Ulmenring" priority="10" type="highway.tertiary">
        <lane id="-282_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="98.09" shape="919.55,696.90 893.61,602.30"/>
    </edge>
    <edge id="-283" from="251" to="246" name="Kieferngasse" priority="3" type="highway.residential">
        <lane id="-283_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="90.13" shape="824.40,825.78 791.75,741.77"/>
    </edge>
    <edge id="-284" from="281" to="246" name="Pappelweg" priority="10" type="highway.tertiary">
        <lane id="-284_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="121.47" shape="916.06,706.66 796.85,729.99"/>
    </edge>
    <edge id="-285" from="254" to="251" name="Pappelring" priority="3" type="highway.residential">
        <lane id="-285_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="79.43" shape="780.78,907.95 823.05,840.71"/>
    </edge>
    <edge id="-288" from="286" to="251" name="Tannenallee" priority="3" type="highway.residential" shape="874.08,929.58 857.92,878.80 829.25,833.85">
        <lane id="-288_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="84.77" shape="868.81,918.28 856.46,879.48 832.77,842.34"/>
    </edge>
    <edge id="-289" from="286" to="254" name="Rosenring" priority="11" type="highway.secondary">
        <lane id="-289_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="78.22" shape="863.39,933.32 785.57,925.44"/>
        <lane id="-289_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="78.22" shape="863.71,930.14 785.89,922.25"/>
    </edge>
    <edge id="-290" from="286" to="259" name="Rosenweg" priority="10" type="highway.tertiary">
        <lane id="-290_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="118.22" shape="871.90,940.81 833.35,1052.57"/>
    </edge>
    <edge id="-292" from="291" to="259" name="Weidenstrasse" priority="3" type="highway.residential">
        <lane id="-292_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="147.74" shape="983.40,1032.52 838.40,1060.82"/>
    </edge>
    <edge id="-295" from="293" to="263" name="Nelkenstrasse" priority="11" type="highway.secondary" shape="994.92,176.40 956.16,133.06 927.31,82.62">
        <lane id="-295_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="99.95" shape="987.26,175.04 952.24,135.88 928.53,94.43"/>
        <lane id="-295_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="99.95" shape="989.65,172.91 954.85,134.00 931.31,92.84"/>
    </edge>
    <edge id="-298" from="296" to="263" name="Tannenweg" priority="10" type="highway.tertiary" shape="1062.46,52.03 997.60,79.24 927.31,82.62">
        <lane id="-298_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="122.95" shape="1058.01,55.63 997.96,80.82 940.19,83.60"/>
    </edge>
    <edge id="-299" from="269" to="293" name="Lindenallee" priority="10" type="highway.tertiary">
        <lane id="-299_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="84.62" shape="935.22,249.75 987.52,183.22"/>
    </edge>
    <edge id="-3" from="2" to="1" name="Tannenallee" priority="10" type="highway.tertiary">
        <lane id="-3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="104.54" shape="77.25,156.51 52.40,54.97"/>
    </edge>
    <edge id="-30" from="29" to="25" name="Birkenstrasse" priority="11" type="highway.secondary">
        <lane id="-30_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="73.97" shape="190.27,559.96 118.66,578.47"/>
        <lane id="-30_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="73.97" shape="189.47,556.86 117.85,575.37"/>
    </edge>
    <edge id="-301" from="300" to="293" name="Ahornweg" priority="10" type="highway.tertiary">
        <lane id="-301_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="59.59" shape="1063.21,191.91 1004.81,180.04"/>
    </edge>
    <edge id="-304" from="302" to="293" name="Erlenring" priority="3" type="highway.residential" shape="1006.97,261.11 1009.62,217.52 994.92,176.40">
        <lane id="-304_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="59.91" shape="1006.40,244.06 1008.00,217.75 996.71,186.16"/>
    </edge>
    <edge id="-305" from="302" to="269" name="Eschenring" priority="3" type="highway.residential">
        <lane id="-305_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="57.89" shape="998.24,262.46 940.38,260.77"/>
    </edge>
    <edge id="-306" from="275" to="272" name="Tannenallee" priority="3" type="highway.residential">
        <lane id="-306_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="114.46" shape="902.71,515.70 964.96,419.64"/>
    </edge>
    <edge id="-308" from="302" to="272" name="Weidenallee" priority="3" type="highway.residential" shape="1006.97,261.11 976.22,333.54 971.77,412.08">
        <lane id="-308_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="136.98" shape="1003.42,273.58 977.80,333.91 973.76,405.23"/>
    </edge>
    <edge id="-311" from="309" to="272" name="Pappelweg" priority="3" type="highway.residential" shape="1053.96,502.77 1005.73,463.85 971.77,412.08">
        <lane id="-311_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="106.69" shape="1046.11,498.49 1004.53,464.94 975.32,420.41"/>
    </edge>
    <edge id="-313" from="279" to="275" name="Pappelstrasse" priority="10" type="highway.tertiary" shape="989.67,594.43 951.53,550.29 899.98,522.85">
        <lane id="-313_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="92.85" shape="981.24,587.12 950.51,551.56 910.03,530.01"/>
    </edge>
    <edge id="-314" from="309" to="279" name="Lindengasse" priority="3" type="highway.residential">
        <lane id="-314_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="93.57" shape="1049.67,511.67 995.94,588.27"/>
    </edge>
    <edge id="-317" from="315" to="279" name="Ulmenstrasse" priority="3" type="highway.residential" shape="1102.48,616.10 1045.44,608.55 989.67,594.43">
        <lane id="-317_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="95.37" shape="1091.13,616.21 1045.14,610.12 997.65,598.10"/>
    </edge>
    <edge id="-319" from="318" to="281" name="Buchenstrasse" priority="3" type="highway.residential">
        <lane id="-319_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="102.95" shape="952.40,812.64 924.23,713.62"/>
    </edge>
    <edge id="-32" from="31" to="26" name="Rosengasse" priority="11" type="highway.secondary">
        <lane id="-32_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="82.69" shape="60.94,783.75 20.39,711.68"/>
        <lane id="-32_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="82.69" shape="63.73,782.18 23.18,710.11"/>
    </edge>
    <edge id="-321" from="320" to="281" name="Lindenallee" priority="3" type="highway.residential">
        <lane id="-321_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="77.16" shape="1005.76,730.92 932.05,708.11"/>
    </edge>
    <edge id="-322" from="320" to="318" name="Eichenallee" priority="10" type="highway.tertiary">
        <lane id="-322_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="80.52" shape="1008.29,743.99 965.60,812.26"/>
    </edge>
    <edge id="-324" from="323" to="318" name="Kastanienring" priority="11" type="highway.secondary">
        <lane id="-324_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="63.56" shape="1032.50,827.05 968.94,827.66"/>
        <lane id="-324_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="63.56" shape="1032.46,823.85 968.91,824.47"/>
    </edge>
    <edge id="-327" from="325" to="318" name="Ulmenring" priority="3" type="highway.residential" shape="1007.86,932.99 974.47,881.66 957.01,822.98">
        <lane id="-327_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="100.64" shape="1000.68,924.89 973.00,882.34 958.78,834.53"/>
    </edge>
    <edge id="-328" from="325" to="291" name="Pappelring" priority="10" type="highway.tertiary">
        <lane id="-328_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="67.25" shape="1005.16,955.40 992.38,1021.43"/>
    </edge>
    <edge id="-331" from="329" to="291" name="Eichenring" priority="3" type="highway.residential" shape="1043.70,1027.46 1016.22,1024.13 989.14,1029.77">
        <lane id="-331_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="39.18" shape="1036.73,1028.23 1016.29,1025.75 998.09,1029.54"/>
    </edge>
    <edge id="-333" from="300" to="296" name="Lindenring" priority="10" type="highway.tertiary" shape="1077.20,193.12 1053.75,124.25 1062.46,52.03">
        <lane id="-333_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="131.15" shape="1072.60,184.57 1052.12,124.42 1060.21,57.30"/>
    </edge>
    <edge id="-334" from="302" to="300" name="Buchenstrasse" priority="11" type="highway.secondary">
        <lane id="-334_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="69.74" shape="1014.94,246.71 1065.05,198.21"/>
        <lane id="-334_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="69.74" shape="1017.16,249.01 1067.27,200.50"/>
    </edge>
    <edge id="-337" from="309" to="335" name="Rosenweg" priority="3" type="highway.residential" shape="1053.96,502.77 1075.18,430.40 1123.47,372.36">
        <lane id="-337_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="142.79" shape="1054.90,493.88 1073.74,429.63 1122.24,371.34"/>
    </edge>
    <edge id="-338" from="315" to="309" name="Eichenweg" priority="10" type="highway.tertiary">
        <lane id="-338_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="103.91" shape="1097.22,607.88 1056.33,512.36"/>
    </edge>
    <edge id="-340" from="320" to="315" name="Birkengasse" priority="3" type="highway.residential" shape="1014.03,731.80 1045.46,664.22 1102.48,616.10">
        <lane id="-340_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="131.82" shape="1015.44,724.97 1044.16,663.23 1092.86,622.13"/>
    </edge>
    <edge id="-342" from="323" to="320" name="Erlenweg" priority="10" type="highway.tertiary" shape="1043.91,822.14 1018.84,780.31 1014.03,731.80">
        <lane id="-342_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="71.56" shape="1035.70,811.56 1017.28,780.82 1013.76,745.27"/>
    </edge>
    <edge id="-343" from="325" to="323" name="Lindenallee" priority="3" type="highway.residential">
        <lane id="-343_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="94.04" shape="1009.65,922.32 1038.73,832.89"/>
    </edge>
    <edge id="-345" from="329" to="325" name="Eichenstrasse" priority="3" type="highway.residential" shape="1043.70,1027.46 1015.64,984.05 1007.86,932.99">
        <lane id="-345_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="74.68" shape="1038.65,1022.59 1014.11,984.63 1009.67,955.49"/>
    </edge>
    <edge id="-35" from="33" to="26" name="Tannenstrasse" priority="10" type="highway.tertiary" shape="149.18,703.80 84.52,694.70 19.46,700.23">
        <lane id="-35_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="107.38" shape="138.70,703.94 84.48,696.31 32.04,700.77"/>
    </edge>
    <edge id="-37" from="36" to="31" name="Birkenallee" priority="3" type="highway.residential">
        <lane id="-37_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="99.70" shape="4.73,884.31 60.20,801.47"/>
    </edge>
    <edge id="-39" from="33" to="31" name="Lindenstrasse" priority="3" type="highway.residential" shape="149.18,703.80 108.07,745.50 69.89,789.87">
        <lane id="-39_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="94.66" shape="143.05,712.30 109.25,746.58 78.91,781.84"/>
    </edge>
    <edge id="-41" from="40" to="31" name="Ulmenstrasse" priority="11" type="highway.secondary">
        <lane id="-41_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="94.93" shape="95.62,895.35 69.07,804.21"/>
        <lane id="-41_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="94.93" shape="98.69,894.46 72.14,803.31"/>
    </edge>
    <edge id="-44" from="42" to="36" name="Rosenring" priority="10" type="highway.tertiary" shape="56.35,996.92 30.29,944.44 0.00,894.26">
        <lane id="-44_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="99.20" shape="50.97,989.68 28.89,945.21 3.28,902.79"/>
    </edge>
    <edge id="-46" from="40" to="36" name="Eschenstrasse" priority="3" type="highway.residential" shape="103.73,906.03 53.22,888.27 0.00,894.26">
        <lane id="-46_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="81.30" shape="89.84,902.84 53.03,889.90 11.01,894.63"/>
    </edge>
    <edge id="-48" from="40" to="42" name="Eschenweg" priority="3" type="highway.residential" shape="103.73,906.03 90.17,956.73 56.35,996.92">
        <lane id="-48_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="81.69" shape="102.21,917.90 91.62,957.49 65.41,988.64"/>
    </edge>
    <edge id="-5" from="4" to="1" name="Lindenallee" priority="3" type="highway.residential">
        <lane id="-5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="122.97" shape="173.93,15.52 56.58,52.30"/>
    </edge>
    <edge id="-51" from="49" to="42" name="Erlenring" priority="10" type="highway.tertiary" shape="183.97,987.99 119.92,988.99 56.35,996.92">
        <lane id="-51_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="102.27" shape="170.48,989.80 120.03,990.59 68.62,997.00"/>
    </edge>
    <edge id="-53" from="52" to="4" name="Rosenring" priority="11" type="highway.secondary">
        <lane id="-53_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="103.86" shape="274.10,54.65 177.83,15.68"/>
        <lane id="-53_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="103.86" shape="275.30,51.68 179.03,12.72"/>
    </edge>
    <edge id="-54" from="16" to="8" name="Lindenstrasse" priority="11" type="highway.secondary">
        <lane id="-54_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="67.27" shape="185.56,247.04 204.28,182.43"/>
        <lane id="-54_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="67.27" shape="188.63,247.93 207.35,183.32"/>
    </edge>
    <edge id="-56" from="55" to="8" name="Tannenallee" priority="11" type="highway.secondary">
        <lane id="-56_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="104.16" shape="325.41,133.08 227.60,168.90"/>
        <lane id="-56_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="104.16" shape="324.30,130.07 226.50,165.90"/>
    </edge>
    <edge id="-58" from="57" to="8" name="Buchenring" priority="11" type="highway.secondary">
        <lane id="-58_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="79.28" shape="274.10,241.54 220.05,183.54"/>
        <lane id="-58_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="79.28" shape="276.44,239.36 222.39,181.36"/>
    </edge>
    <edge id="-59" from="19" to="16" name="Ahornallee" priority="3" type="highway.residential">
        <lane id="-59_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="59.30" shape="207.01,334.91 189.82,278.15"/>
    </edge>
    <edge id="-60" from="57" to="16" name="Eschenstrasse" priority="11" type="highway.secondary">
        <lane id="-60_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="72.90" shape="272.85,257.11 200.35,264.72"/>
        <lane id="-60_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="72.90" shape="272.52,253.93 200.02,261.54"/>
    </edge>
    <edge id="-62" from="57" to="19" name="Nelkenring" priority="3" type="highway.residential" shape="289.09,250.58 260.36,305.30 211.03,342.67">
        <lane id="-62_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="97.66" shape="284.08,263.57 261.61,306.36 222.29,336.14"/>
    </edge>
    <edge id="-65" from="63" to="19" name="Tannenstrasse" priority="11" type="highway.secondary" shape="318.24,377.71 262.48,366.74 211.03,342.67">
        <lane id="-65_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="92.90" shape="306.98,380.39 260.98,371.34 218.95,351.67"/>
        <lane id="-65_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="92.90" shape="307.60,377.25 261.98,368.27 220.31,348.78"/>
    </edge>
    <edge id="-67" from="29" to="22" name="Eschengasse" priority="3" type="highway.residential" shape="202.35,551.88 163.25,524.68 125.50,495.63">
        <lane id="-67_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="67.55" shape="188.97,544.52 162.30,525.97 134.51,504.58"/>
    </edge>
    <edge id="-69" from="68" to="22" name="Erlenring" priority="3" type="highway.residential">
        <lane id="-69_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="87.68" shape="225.71,491.54 138.17,496.51"/>
    </edge>
    <edge id="-7" from="6" to="2" name="Ulmenallee" priority="10" type="highway.tertiary">
        <lane id="-7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="79.92" shape="33.64,233.60 76.28,166.01"/>
    </edge>
    <edge id="-70" from="68" to="29" name="Buchenstrasse" priority="3" type="highway.residential">
        <lane id="-70_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="53.35" shape="232.17,498.68 207.32,545.88"/>
    </edge>
    <edge id="-72" from="71" to="29" name="Buchenallee" priority="3" type="highway.residential">
        <lane id="-72_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="112.61" shape="315.87,599.40 211.43,557.27"/>
    </edge>
    <edge id="-75" from="73" to="33" name="Erlenallee" priority="3" type="highway.residential" shape="230.81,708.24 190.10,704.06 149.18,703.80">
        <lane id="-75_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="65.34" shape="219.71,708.71 190.01,705.66 154.52,705.43"/>
    </edge>
    <edge id="-77" from="73" to="76" name="Eichenstrasse" priority="11" type="highway.secondary">
        <lane id="-77_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="84.71" shape="231.20,725.35 209.31,807.18"/>
        <lane id="-77_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="84.71" shape="228.11,724.52 206.22,806.35"/>
    </edge>
    <edge id="-80" from="78" to="76" name="Birkenstrasse" priority="3" type="highway.residential" shape="283.83,772.48 237.16,791.36 199.61,824.85">
        <lane id="-80_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="67.85" shape="273.56,778.36 238.02,792.74 216.00,812.38"/>
    </edge>
    <edge id="-82" from="81" to="76" name="Birkenallee" priority="11" type="highway.secondary">
        <lane id="-82_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="114.76" shape="259.41,930.03 198.78,832.60"/>
        <lane id="-82_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="114.76" shape="262.13,928.34 201.49,830.91"/>
    </edge>
    <edge id="-84" from="49" to="40" name="Erlenweg" priority="11" type="highway.secondary" shape="183.97,987.99 152.36,938.72 103.73,906.03">
        <lane id="-84_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="94.50" shape="173.60,980.71 148.86,942.15 109.00,915.36"/>
        <lane id="-84_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="94.50" shape="176.29,978.98 151.19,939.86 110.79,912.70"/>
    </edge>
    <edge id="-85" from="81" to="49" name="Eichenweg" priority="3" type="highway.residential">
        <lane id="-85_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="78.74" shape="259.45,940.48 193.57,983.61"/>
    </edge>
    <edge id="-88" from="86" to="49" name="Kiefernstrasse" priority="3" type="highway.residential" shape="320.92,1019.63 249.97,1014.45 183.97,987.99">
        <lane id="-88_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="122.31" shape="310.53,1020.48 249.61,1016.03 192.79,993.25"/>
    </edge>
    <edge id="-89" from="55" to="52" name="Eschenstrasse" priority="3" type="highway.residential">
        <lane id="-89_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="65.75" shape="324.37,116.98 287.31,62.68"/>
    </edge>
    <edge id="-91" from="90" to="52" name="Nelkenweg" priority="11" type="highway.secondary">
        <lane id="-91_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="79.07" shape="359.27,12.31 291.53,53.11"/>
        <lane id="-91_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="79.07" shape="357.62,9.57 289.88,50.37"/>
    </edge>
    <edge id="-92" from="90" to="55" name="Ulmengasse" priority="3" type="highway.residential">
        <lane id="-92_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="103.42" shape="366.94,16.85 336.77,115.76"/>
    </edge>
    <edge id="-94" from="93" to="55" name="Pappelallee" priority="11" type="highway.secondary">
        <lane id="-94_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="101.86" shape="435.13,161.70 337.64,132.18"/>
        <lane id="-94_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="101.86" shape="436.06,158.64 338.57,129.12"/>
    </edge>
    <edge id="-97" from="95" to="57" name="Fichtenweg" priority="3" type="highway.residential" shape="399.58,239.26 345.46,255.83 289.09,250.58">
        <lane id="-97_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="91.97" shape="388.72,244.26 345.63,257.45 298.93,253.10"/>
    </edge>
    <edge id="-99" from="68" to="63" name="Erlenallee" priority="10" type="highway.tertiary" shape="235.26,489.39 277.14,433.85 318.24,377.71">
        <lane id="-99_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="121.07" shape="237.28,484.05 275.86,432.90 309.53,386.90"/>
    </edge>
    <edge id="10" from="2" to="8" name="Ulmengasse" priority="3" type="highway.residential" shape="80.37,162.53 147.42,152.32 213.14,169.09">
        <lane id="10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="119.06" shape="86.64,159.96 147.50,150.69 203.22,164.91"/>
    </edge>
    <edge id="101" from="63" to="100" name="Weidenring" priority="11" type="highway.secondary">
        <lane id="101_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="74.41" shape="322.78,372.68 397.11,369.05"/>
        <lane id="101_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="74.41" shape="322.94,375.88 397.26,372.24"/>
    </edge>
    <edge id="104" from="71" to="102" name="Lindenring" priority="3" type="highway.residential" shape="322.19,600.23 363.02,557.35 388.67,504.05">
        <lane id="104_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="81.78" shape="335.18,584.26 361.69,556.43 380.48,517.37"/>
    </edge>
    <edge id="106" from="71" to="105" name="Ulmengasse" priority="11" type="highway.secondary">
        <lane id="106_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="48.67" shape="340.16,591.12 387.57,580.10"/>
        <lane id="106_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="48.67" shape="340.88,594.24 388.29,583.22"/>
    </edge>
    <edge id="108" from="71" to="107" name="Nelkenweg" priority="3" type="highway.residential">
        <lane id="108_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="85.58" shape="330.92,609.19 382.29,677.63"/>
    </edge>
    <edge id="109" from="73" to="78" name="Lindenweg" priority="11" type="highway.secondary">
        <lane id="109_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="57.50" shape="244.97,717.85 281.56,762.19"/>
        <lane id="109_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="57.50" shape="242.50,719.89 279.10,764.23"/>
    </edge>
    <edge id="111" from="78" to="110" name="Nelkenstrasse" priority="10" type="highway.tertiary">
        <lane id="111_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="118.59" shape="293.51,770.94 412.09,771.64"/>
    </edge>
    <edge id="112" from="81" to="86" name="Weidenring" priority="3" type="highway.residential">
        <lane id="112_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="78.17" shape="274.01,941.37 315.37,1007.71"/>
    </edge>
    <edge id="114" from="81" to="113" name="Buchenring" priority="3" type="highway.residential">
        <lane id="114_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="75.48" shape="277.59,932.63 352.87,938.09"/>
    </edge>
    <edge id="115" from="86" to="113" name="Tannengasse" priority="11" type="highway.secondary">
        <lane id="115_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="67.83" shape="322.20,1007.55 355.41,948.40"/>
        <lane id="115_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="67.83" shape="324.99,1009.12 358.20,949.97"/>
    </edge>
    <edge id="117" from="86" to="116" name="Rosenweg" priority="3" type="highway.residential">
        <lane id="117_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="87.30" shape="332.23,1021.26 416.05,1045.66"/>
    </edge>
    <edge id="12" from="6" to="11" name="Kiefernallee" priority="3" type="highway.residential">
        <lane id="12_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="128.18" shape="36.43,237.14 114.28,338.98"/>
    </edge>
    <edge id="120" from="90" to="118" name="Buchenweg" priority="3" type="highway.residential" shape="370.41,0.00 438.18,9.39 505.72,20.30">
        <lane id="120_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="129.86" shape="377.30,-0.66 438.42,7.81 505.70,18.68"/>
    </edge>
    <edge id="121" from="93" to="95" name="Buchenweg" priority="10" type="highway.tertiary">
        <lane id="121_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="70.14" shape="440.69,170.24 406.00,231.21"/>
    </edge>
    <edge id="123" from="93" to="122" name="Pappelweg" priority="10" type="highway.tertiary">
        <lane id="123_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="97.71" shape="455.31,155.41 550.17,131.96"/>
    </edge>
    <edge id="126" from="93" to="124" name="Kiefernallee" priority="3" type="highway.residential" shape="444.88,159.64 470.05,201.04 510.05,228.50">
        <lane id="126_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="74.06" shape="451.15,166.87 471.24,199.92 500.42,219.95"/>
    </edge>
    <edge id="128" from="95" to="100" name="Nelkenweg" priority="11" type="highway.secondary" shape="399.58,239.26 397.57,306.75 409.19,373.26">
        <lane id="128_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="113.59" shape="404.09,248.95 402.38,306.40 411.98,361.35"/>
        <lane id="128_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="113.59" shape="400.90,248.85 399.17,306.63 408.83,361.90"/>
    </edge>
    <edge id="129" from="95" to="124" name="Lindenweg" priority="10" type="highway.tertiary">
        <lane id="129_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="88.04" shape="409.55,236.68 497.17,228.15"/>
    </edge>
    <edge id="130" from="100" to="102" name="Tannenallee" priority="11" type="highway.secondary">
        <lane id="130_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="103.71" shape="411.39,390.20 395.32,492.65"/>
        <lane id="130_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="103.71" shape="408.23,389.70 392.16,492.16"/>
    </edge>
    <edge id="133" from="100" to="131" name="Eschenring" priority="11" type="highway.secondary" shape="409.19,373.26 449.49,412.56 471.93,464.12">
        <lane id="133_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="86.13" shape="424.28,381.27 453.52,409.78 471.84,451.88"/>
        <lane id="133_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="86.13" shape="422.04,383.56 450.83,411.63 468.91,453.16"/>
    </edge>
    <edge id="134" from="102" to="105" name="Fichtenstrasse" priority="3" type="highway.residential">
        <lane id="134_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="54.02" shape="392.01,518.78 398.30,572.43"/>
    </edge>
    <edge id="135" from="102" to="131" name="Erlengasse" priority="10" type="highway.tertiary">
        <lane id="135_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="68.08" shape="400.58,496.57 461.96,467.13"/>
    </edge>
    <edge id="136" from="105" to="107" name="Erlengasse" priority="10" type="highway.tertiary">
        <lane id="136_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="82.13" shape="398.42,594.51 391.11,676.32"/>
    </edge>
    <edge id="139" from="105" to="137" name="Eschenstrasse" priority="3" type="highway.residential" shape="397.88,582.63 434.37,621.31 466.63,663.54">
        <lane id="139_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="86.83" shape="406.67,589.62 435.59,620.27 462.71,655.78"/>
    </edge>
    <edge id="141" from="107" to="110" name="Kastanienring" priority="10" type="highway.tertiary" shape="388.42,688.46 406.11,730.26 420.56,773.29">
        <lane id="141_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="67.67" shape="392.82,694.75 407.61,729.69 417.07,757.88"/>
    </edge>
    <edge id="142" from="107" to="137" name="Eschenring" priority="3" type="highway.residential">
        <lane id="142_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="60.18" shape="396.33,684.26 453.67,665.99"/>
    </edge>
    <edge id="144" from="110" to="137" name="Erlenstrasse" priority="10" type="highway.tertiary" shape="420.56,773.29 433.13,714.06 466.63,663.54">
        <lane id="144_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="92.96" shape="422.26,757.58 431.63,713.43 458.06,673.57"/>
    </edge>
    <edge id="146" from="110" to="145" name="Weidenstrasse" priority="3" type="highway.residential">
        <lane id="146_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="75.84" shape="427.58,773.93 499.55,797.85"/>
    </edge>
    <edge id="147" from="113" to="116" name="Tannengasse" priority="3" type="highway.residential">
        <lane id="147_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="96.56" shape="373.28,951.54 420.52,1035.75"/>
    </edge>
    <edge id="149" from="113" to="148" name="Eschenweg" priority="3" type="highway.residential">
        <lane id="149_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="56.05" shape="373.05,937.22 427.75,924.97"/>
    </edge>
    <edge id="15" from="11" to="13" name="Erlengasse" priority="3" type="highway.residential" shape="119.42,348.34 87.44,395.21 43.05,430.64">
        <lane id="15_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="95.51" shape="117.18,354.46 88.63,396.31 53.58,424.28"/>
    </edge>
    <edge id="151" from="116" to="148" name="Kastanienallee" priority="11" type="highway.secondary" shape="426.96,1050.50 445.44,988.50 438.65,924.17">
        <lane id="151_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="78.66" shape="426.55,1035.08 440.57,988.05 437.53,959.26"/>
        <lane id="151_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="78.66" shape="429.61,1035.99 443.82,988.35 440.71,958.93"/>
    </edge>
    <edge id="154" from="116" to="152" name="Ulmenring" priority="3" type="highway.residential" shape="426.96,1050.50 467.24,1043.88 508.05,1042.65">
        <lane id="154_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="58.99" shape="439.21,1046.87 467.09,1042.28 497.81,1041.36"/>
    </edge>
    <edge id="157" from="118" to="155" name="Eichenweg" priority="3" type="highway.residential" shape="505.72,20.30 561.72,19.42 615.15,36.23">
        <lane id="157_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="104.38" shape="505.98,18.70 561.95,17.82 608.12,32.34"/>
    </edge>
    <edge id="159" from="122" to="124" name="Rosenallee" priority="10" type="highway.tertiary" shape="564.39,130.09 526.26,173.27 510.05,228.50">
        <lane id="159_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="91.79" shape="556.15,141.83 527.69,174.06 513.95,220.88"/>
    </edge>
    <edge id="160" from="122" to="155" name="Buchenallee" priority="3" type="highway.residential">
        <lane id="160_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="93.41" shape="565.56,124.57 610.00,42.40"/>
    </edge>
    <edge id="162" from="124" to="161" name="Ulmenweg" priority="3" type="highway.residential">
        <lane id="162_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="93.46" shape="517.70,228.43 609.28,247.09"/>
    </edge>
    <edge id="164" from="163" to="131" name="Fichtenring" priority="3" type="highway.residential">
        <lane id="164_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="124.95" shape="556.71,355.12 481.14,454.63"/>
    </edge>
    <edge id="166" from="163" to="165" name="Tannenstrasse" priority="3" type="highway.residential">
        <lane id="166_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="69.83" shape="570.65,345.94 640.37,349.88"/>
    </edge>
    <edge id="168" from="163" to="167" name="Ulmenring" priority="10" type="highway.tertiary">
        <lane id="168_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="113.76" shape="566.85,354.79 620.36,455.18"/>
    </edge>
    <edge id="170" from="131" to="169" name="Kastanienstrasse" priority="10" type="highway.tertiary">
        <lane id="170_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="108.61" shape="477.10,468.69 539.55,557.55"/>
    </edge>
    <edge id="172" from="169" to="167" name="Buchenstrasse" priority="11" type="highway.secondary" shape="544.59,567.51 590.98,521.23 623.44,464.36">
        <lane id="172_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="93.91" shape="552.25,553.09 587.13,518.29 609.05,479.90"/>
        <lane id="172_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="93.91" shape="554.51,555.36 589.70,520.25 611.82,481.48"/>
    </edge>
    <edge id="175" from="169" to="173" name="Pappelring" priority="10" type="highway.tertiary" shape="544.59,567.51 585.50,566.02 626.34,563.29">
        <lane id="175_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="51.79" shape="561.38,565.30 585.42,564.42 613.10,562.57"/>
    </edge>
    <edge id="178" from="137" to="176" name="Ahornring" priority="3" type="highway.residential" shape="466.63,663.54 515.55,691.69 566.05,716.89">
        <lane id="178_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="94.90" shape="473.50,665.65 516.31,690.28 557.03,710.60"/>
    </edge>
    <edge id="179" from="145" to="176" name="Ahornallee" priority="11" type="highway.secondary">
        <lane id="179_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="79.77" shape="511.90,788.53 556.53,722.41"/>
        <lane id="179_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="79.77" shape="514.55,790.32 559.19,724.20"/>
    </edge>
    <edge id="18" from="11" to="16" name="Tannengasse" priority="11" type="highway.secondary" shape="119.42,348.34 162.38,312.10 186.41,261.36">
        <lane id="18_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="79.43" shape="128.33,334.54 158.49,309.10 175.30,273.61"/>
        <lane id="18_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="79.43" shape="130.39,336.99 161.08,311.10 178.19,274.98"/>
    </edge>
    <edge id="181" from="145" to="180" name="Rosenstrasse" priority="10" type="highway.tertiary">
        <lane id="181_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="111.95" shape="523.09,799.28 634.43,787.63"/>
    </edge>
    <edge id="184" from="145" to="182" name="Rosenweg" priority="11" type="highway.secondary" shape="508.30,802.44 531.05,861.97 567.26,914.47">
        <lane id="184_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="106.28" shape="516.00,809.15 535.33,859.72 564.71,902.33"/>
        <lane id="184_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="106.28" shape="513.01,810.29 532.48,861.22 562.08,904.14"/>
    </edge>
    <edge id="186" from="148" to="152" name="Tannenstrasse" priority="10" type="highway.tertiary" shape="438.65,924.17 466.33,987.49 508.05,1042.65">
        <lane id="186_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="92.41" shape="454.25,955.85 467.72,986.68 503.18,1033.55"/>
    </edge>
    <edge id="187" from="148" to="182" name="Lindenallee" priority="10" type="highway.tertiary">
        <lane id="187_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="107.18" shape="447.02,921.93 553.90,913.87"/>
    </edge>
    <edge id="190" from="152" to="188" name="Nelkenring" priority="3" type="highway.residential" shape="508.05,1042.65 573.50,1041.94 637.72,1029.21">
        <lane id="190_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="116.41" shape="513.65,1040.99 573.33,1040.34 628.97,1029.31"/>
    </edge>
    <edge id="192" from="155" to="191" name="Lindengasse" priority="10" type="highway.tertiary">
        <lane id="192_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="95.09" shape="621.92,36.53 713.22,63.08"/>
    </edge>
    <edge id="194" from="193" to="161" name="Lindenstrasse" priority="3" type="highway.residential">
        <lane id="194_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="87.59" shape="675.32,171.64 625.20,243.48"/>
    </edge>
    <edge id="195" from="193" to="191" name="Eichengasse" priority="3" type="highway.residential">
        <lane id="195_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="83.86" shape="682.51,152.26 714.90,74.90"/>
    </edge>
    <edge id="197" from="193" to="196" name="Eichengasse" priority="10" type="highway.tertiary">
        <lane id="197_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="83.43" shape="689.58,158.83 772.20,147.25"/>
    </edge>
    <edge id="199" from="193" to="198" name="Buchenallee" priority="10" type="highway.tertiary">
        <lane id="199_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="77.21" shape="684.57,171.94 704.01,246.66"/>
    </edge>
    <edge id="200" from="161" to="165" name="Tannenweg" priority="11" type="highway.secondary">
        <lane id="200_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="84.98" shape="626.04,258.49 653.09,339.05"/>
        <lane id="200_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="84.98" shape="623.00,259.51 650.05,340.07"/>
    </edge>
    <edge id="201" from="161" to="198" name="Buchenring" priority="3" type="highway.residential">
        <lane id="201_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="65.85" shape="630.53,249.61 696.29,253.13"/>
    </edge>
    <edge id="203" from="165" to="198" name="Kiefernring" priority="3" type="highway.residential" shape="652.43,352.17 686.13,307.75 704.57,255.17">
        <lane id="203_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="83.11" shape="659.57,340.11 684.70,306.98 698.45,267.80"/>
    </edge>
    <edge id="205" from="165" to="204" name="Eschenallee" priority="3" type="highway.residential">
        <lane id="205_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="62.89" shape="662.62,350.97 725.46,353.43"/>
    </edge>
    <edge id="206" from="167" to="173" name="Eichengasse" priority="3" type="highway.residential">
        <lane id="206_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="65.44" shape="625.67,485.83 627.59,551.25"/>
    </edge>
    <edge id="209" from="167" to="207" name="Buchenallee" priority="3" type="highway.residential" shape="623.44,464.36 655.59,461.64 686.42,471.16">
        <lane id="209_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="50.50" shape="630.31,462.17 655.76,460.02 679.61,467.38"/>
    </edge>
    <edge id="21" from="11" to="19" name="Pappelstrasse" priority="10" type="highway.tertiary" shape="119.42,348.34 165.53,350.27 211.03,342.67">
        <lane id="21_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="64.36" shape="136.42,347.45 165.43,348.66 200.27,342.84"/>
    </edge>
    <edge id="211" from="173" to="207" name="Fichtenallee" priority="10" type="highway.tertiary" shape="626.34,563.29 663.53,521.86 686.42,471.16">
        <lane id="211_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="90.78" shape="633.43,552.99 662.17,520.98 681.82,477.45"/>
    </edge>
    <edge id="213" from="173" to="212" name="Ulmenstrasse" priority="11" type="highway.secondary">
        <lane id="213_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="99.57" shape="637.63,561.95 732.24,593.00"/>
        <lane id="213_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="99.57" shape="636.64,564.99 731.24,596.04"/>
    </edge>
    <edge id="215" from="176" to="180" name="Ahornstrasse" priority="11" type="highway.secondary" shape="566.05,716.89 614.29,744.01 648.01,787.82">
        <lane id="215_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="90.34" shape="577.03,717.56 617.50,740.31 644.68,775.62"/>
        <lane id="215_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="90.34" shape="575.46,720.35 615.36,742.78 642.14,777.58"/>
    </edge>
    <edge id="217" from="180" to="216" name="Ulmenstrasse" priority="3" type="highway.residential">
        <lane id="217_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="78.65" shape="654.99,779.71 714.65,728.46"/>
    </edge>
    <edge id="218" from="182" to="188" name="Weidengasse" priority="3" type="highway.residential">
        <lane id="218_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="113.72" shape="574.90,923.86 634.41,1020.76"/>
    </edge>
    <edge id="221" from="182" to="219" name="Pappelweg" priority="3" type="highway.residential" shape="567.26,914.47 629.72,931.01 691.02,951.44">
        <lane id="221_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="107.12" shape="579.27,915.99 630.18,929.48 681.84,946.69"/>
    </edge>
    <edge id="222" from="188" to="219" name="Tannenweg" priority="3" type="highway.residential">
        <lane id="222_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="75.98" shape="641.86,1020.34 684.81,957.67"/>
    </edge>
    <edge id="224" from="188" to="223" name="Weidenallee" priority="10" type="highway.tertiary">
        <lane id="224_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="91.75" shape="647.45,1028.19 739.04,1033.68"/>
    </edge>
    <edge id="225" from="191" to="196" name="Weidenweg" priority="3" type="highway.residential">
        <lane id="225_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="80.64" shape="727.12,73.33 776.09,137.40"/>
    </edge>
    <edge id="227" from="191" to="226" name="Birkenallee" priority="3" type="highway.residential">
        <lane id="227_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="62.36" shape="728.14,62.92 788.40,46.87"/>
    </edge>
    <edge id="228" from="196" to="226" name="Buchenring" priority="3" type="highway.residential">
        <lane id="228_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="78.55" shape="781.98,135.90 793.93,58.26"/>
    </edge>
    <edge id="230" from="196" to="229" name="Pappelring" priority="10" type="highway.tertiary">
        <lane id="230_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="60.18" shape="789.85,144.56 849.22,134.70"/>
    </edge>
    <edge id="231" from="198" to="204" name="Lindenstrasse" priority="10" type="highway.tertiary">
        <lane id="231_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="81.24" shape="710.03,268.10 732.90,346.05"/>
    </edge>
    <edge id="232" from="204" to="207" name="Ahornallee" priority="10" type="highway.tertiary">
        <lane id="232_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="108.20" shape="732.19,363.90 691.09,464.00"/>
    </edge>
    <edge id="235" from="204" to="233" name="Pappelweg" priority="10" type="highway.tertiary" shape="733.97,355.36 773.39,317.97 817.73,286.54">
        <lane id="235_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="91.52" shape="739.57,347.84 772.37,316.73 810.15,289.95"/>
    </edge>
    <edge id="238" from="207" to="236" name="Nelkenweg" priority="3" type="highway.residential" shape="686.42,471.16 750.16,476.02 813.05,464.51">
        <lane id="238_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="108.35" shape="694.92,470.20 750.08,474.41 802.24,464.86"/>
    </edge>
    <edge id="24" from="13" to="22" name="Tannengasse" priority="11" type="highway.secondary" shape="43.05,430.64 89.36,456.73 125.50,495.63">
        <lane id="24_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="93.68" shape="54.15,431.39 92.37,452.92 126.62,489.78"/>
        <lane id="24_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="93.68" shape="52.58,434.17 90.36,455.46 124.27,491.96"/>
    </edge>
    <edge id="240" from="212" to="216" name="Weidenallee" priority="11" type="highway.secondary" shape="739.20,600.34 735.85,662.22 723.51,722.95">
        <lane id="240_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="107.76" shape="743.51,609.49 740.62,662.83 729.76,716.32"/>
        <lane id="240_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="107.76" shape="740.32,609.32 737.44,662.42 726.62,715.68"/>
    </edge>
    <edge id="241" from="212" to="236" name="Weidenring" priority="3" type="highway.residential">
        <lane id="241_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="133.99" shape="742.53,590.86 806.54,473.14"/>
    </edge>
    <edge id="243" from="212" to="242" name="Pappelring" priority="3" type="highway.residential">
        <lane id="243_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="133.78" shape="749.25,598.32 882.91,592.77"/>
    </edge>
    <edge id="245" from="216" to="244" name="Eichenstrasse" priority="3" type="highway.residential">
        <lane id="245_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="90.13" shape="728.11,731.04 758.49,815.89"/>
    </edge>
    <edge id="248" from="216" to="246" name="Pappelgasse" priority="3" type="highway.residential" shape="723.51,722.95 756.15,726.81 788.86,729.92">
        <lane id="248_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="46.72" shape="734.31,722.62 756.32,725.22 780.77,727.54"/>
    </edge>
    <edge id="250" from="244" to="246" name="Kiefernstrasse" priority="3" type="highway.residential" shape="763.04,833.33 768.79,779.84 788.86,729.92">
        <lane id="250_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="78.00" shape="763.37,815.31 767.22,779.45 782.86,740.54"/>
    </edge>
    <edge id="253" from="244" to="251" name="Rosenring" priority="3" type="highway.residential" shape="763.04,833.33 796.17,830.19 829.25,833.85">
        <lane id="253_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="49.69" shape="770.77,830.99 796.18,828.58 820.20,831.24"/>
    </edge>
    <edge id="256" from="244" to="254" name="Nelkengasse" priority="3" type="highway.residential" shape="763.04,833.33 767.14,876.75 775.36,919.58">
        <lane id="256_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="67.75" shape="765.31,840.35 768.73,876.52 774.65,907.38"/>
    </edge>
    <edge id="257" from="219" to="223" name="Fichtenweg" priority="3" type="highway.residential">
        <lane id="257_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="80.76" shape="698.82,959.90 744.79,1026.30"/>
    </edge>
    <edge id="258" from="219" to="254" name="Birkengasse" priority="11" type="highway.secondary">
        <lane id="258_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="75.12" shape="697.64,943.81 767.92,917.26"/>
        <lane id="258_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="75.12" shape="698.77,946.80 769.05,920.25"/>
    </edge>
    <edge id="260" from="223" to="259" name="Eichengasse" priority="3" type="highway.residential">
        <lane id="260_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="70.91" shape="754.84,1035.93 822.42,1057.40"/>
    </edge>
    <edge id="262" from="226" to="229" name="Kiefernstrasse" priority="10" type="highway.tertiary" shape="797.41,46.13 826.32,91.62 858.62,134.76">
        <lane id="262_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="85.89" shape="805.47,55.84 827.64,90.71 854.35,126.39"/>
    </edge>
    <edge id="264" from="226" to="263" name="Kiefernring" priority="3" type="highway.residential">
        <lane id="264_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="112.13" shape="809.75,47.93 917.70,78.26"/>
    </edge>
    <edge id="265" from="229" to="263" name="Kastanienweg" priority="10" type="highway.tertiary">
        <lane id="265_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="68.14" shape="863.40,129.12 917.68,87.92"/>
    </edge>
    <edge id="268" from="233" to="266" name="Ahornweg" priority="3" type="highway.residential" shape="817.73,286.54 838.18,341.10 855.25,396.79">
        <lane id="268_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="103.70" shape="822.09,293.61 839.70,340.58 855.39,391.77"/>
    </edge>
    <edge id="27" from="25" to="26" name="Kastanienring" priority="3" type="highway.residential">
        <lane id="27_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="130.44" shape="102.33,585.75 27.05,692.27"/>
    </edge>
    <edge id="270" from="233" to="269" name="Weidenweg" priority="3" type="highway.residential">
        <lane id="270_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="103.01" shape="824.73,283.17 924.74,258.54"/>
    </edge>
    <edge id="271" from="266" to="236" name="Rosenring" priority="3" type="highway.residential">
        <lane id="271_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="67.85" shape="853.72,402.27 817.84,459.85"/>
    </edge>
    <edge id="274" from="266" to="272" name="Rosenweg" priority="3" type="highway.residential" shape="855.25,396.79 912.33,413.42 971.77,412.08">
        <lane id="274_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="102.91" shape="860.94,396.78 912.54,411.81 961.69,410.71"/>
    </edge>
    <edge id="277" from="236" to="275" name="Pappelweg" priority="10" type="highway.tertiary" shape="813.05,464.51 850.10,503.18 899.98,522.85">
        <lane id="277_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="88.35" shape="820.00,469.45 851.01,501.82 891.50,517.79"/>
    </edge>
    <edge id="278" from="242" to="275" name="Ulmengasse" priority="11" type="highway.secondary">
        <lane id="278_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="53.53" shape="888.97,585.71 894.21,532.43"/>
        <lane id="278_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="53.53" shape="892.15,586.02 897.40,532.74"/>
    </edge>
    <edge id="28" from="25" to="22" name="Tannenring" priority="3" type="highway.residential">
        <lane id="28_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="60.61" shape="108.20,563.65 121.80,504.59"/>
    </edge>
    <edge id="280" from="242" to="279" name="Lindenallee" priority="3" type="highway.residential">
        <lane id="280_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="74.92" shape="903.71,592.40 978.64,592.78"/>
    </edge>
    <edge id="282" from="242" to="281" name="Ulmenring" priority="10" type="highway.tertiary">
        <lane id="282_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="98.09" shape="896.70,601.45 922.63,696.05"/>
    </edge>
    <edge id="283" from="246" to="251" name="Kieferngasse" priority="3" type="highway.residential">
        <lane id="283_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="90.13" shape="794.73,740.61 827.38,824.62"/>
    </edge>
    <edge id="284" from="246" to="281" name="Pappelweg" priority="10" type="highway.tertiary">
        <lane id="284_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="121.47" shape="796.23,726.85 915.44,703.52"/>
    </edge>
    <edge id="285" from="251" to="254" name="Pappelring" priority="3" type="highway.residential">
        <lane id="285_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="79.43" shape="825.76,842.41 783.49,909.65"/>
    </edge>
    <edge id="288" from="251" to="286" name="Tannenallee" priority="3" type="highway.residential" shape="829.25,833.85 857.92,878.80 874.08,929.58">
        <lane id="288_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="85.61" shape="835.47,840.62 859.38,878.12 871.86,917.31"/>
    </edge>
    <edge id="289" from="254" to="286" name="Rosenring" priority="11" type="highway.secondary">
        <lane id="289_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="78.22" shape="786.53,915.89 864.35,923.77"/>
        <lane id="289_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="78.22" shape="786.21,919.07 864.03,926.95"/>
    </edge>
    <edge id="290" from="259" to="286" name="Rosenweg" priority="10" type="highway.tertiary">
        <lane id="290_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="118.22" shape="830.32,1051.53 868.87,939.77"/>
    </edge>
    <edge id="292" from="259" to="291" name="Weidenstrasse" priority="3" type="highway.residential">
        <lane id="292_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="147.74" shape="837.79,1057.68 982.79,1029.38"/>
    </edge>
    <edge id="295" from="263" to="293" name="Nelkenstrasse" priority="11" type="highway.secondary" shape="927.31,82.62 956.16,133.06 994.92,176.40">
        <lane id="295_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="98.60" shape="936.87,89.66 960.08,130.24 994.42,168.64"/>
        <lane id="295_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="98.60" shape="934.09,91.25 957.47,132.12 992.03,170.77"/>
    </edge>
    <edge id="298" from="263" to="296" name="Tannenweg" priority="10" type="highway.tertiary" shape="927.31,82.62 997.60,79.24 1062.46,52.03">
        <lane id="298_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="121.83" shape="940.03,80.41 997.24,77.66 1056.77,52.68"/>
    </edge>
    <edge id="299" from="293" to="269" name="Lindenallee" priority="10" type="highway.tertiary">
        <lane id="299_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="84.62" shape="990.04,185.20 937.73,251.72"/>
    </edge>
    <edge id="3" from="1" to="2" name="Tannenallee" priority="10" type="highway.tertiary">
        <lane id="3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="104.54" shape="55.51,54.21 80.36,155.75"/>
    </edge>
    <edge id="30" from="25" to="29" name="Birkenstrasse" priority="11" type="highway.secondary">
        <lane id="30_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="73.97" shape="116.25,569.18 187.86,550.67"/>
        <lane id="30_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="73.97" shape="117.05,572.28 188.66,553.76"/>
    </edge>
    <edge id="301" from="293" to="300" name="Ahornweg" priority="10" type="highway.tertiary">
        <lane id="301_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="59.59" shape="1005.45,176.91 1063.84,188.77"/>
    </edge>
    <edge id="304" from="293" to="302" name="Erlenring" priority="3" type="highway.residential" shape="994.92,176.40 1009.62,217.52 1006.97,261.11">
        <lane id="304_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="61.22" shape="999.72,185.08 1011.24,217.29 1009.60,244.26"/>
    </edge>
    <edge id="305" from="269" to="302" name="Eschenring" priority="3" type="highway.residential">
        <lane id="305_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="57.89" shape="940.47,257.57 998.33,259.26"/>
    </edge>
    <edge id="306" from="272" to="275" name="Tannenallee" priority="3" type="highway.residential">
        <lane id="306_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="114.46" shape="967.65,421.38 905.39,517.44"/>
    </edge>
    <edge id="308" from="272" to="302" name="Weidenallee" priority="3" type="highway.residential" shape="971.77,412.08 976.22,333.54 1006.97,261.11">
        <lane id="308_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="138.09" shape="970.57,405.04 974.64,333.17 1000.47,272.33"/>
    </edge>
    <edge id="311" from="272" to="309" name="Pappelweg" priority="3" type="highway.residential" shape="971.77,412.08 1005.73,463.85 1053.96,502.77">
        <lane id="311_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="105.69" shape="977.99,418.65 1006.93,462.76 1048.12,496.00"/>
    </edge>
    <edge id="313" from="275" to="279" name="Pappelstrasse" priority="10" type="highway.tertiary" shape="899.98,522.85 951.53,550.29 989.67,594.43">
        <lane id="313_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="94.05" shape="911.54,527.19 952.55,549.02 983.66,585.03"/>
    </edge>
    <edge id="314" from="279" to="309" name="Lindengasse" priority="3" type="highway.residential">
        <lane id="314_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="93.57" shape="993.32,586.44 1047.05,509.83"/>
    </edge>
    <edge id="317" from="279" to="315" name="Ulmenstrasse" priority="3" type="highway.residential" shape="989.67,594.43 1045.44,608.55 1102.48,616.10">
        <lane id="317_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="95.00" shape="998.44,595.00 1045.74,606.98 1091.55,613.04"/>
    </edge>
    <edge id="319" from="281" to="318" name="Buchenstrasse" priority="3" type="highway.residential">
        <lane id="319_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="102.95" shape="927.31,712.75 955.48,811.77"/>
    </edge>
    <edge id="32" from="26" to="31" name="Rosengasse" priority="11" type="highway.secondary">
        <lane id="32_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="82.69" shape="28.76,706.97 69.31,779.04"/>
        <lane id="32_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="82.69" shape="25.97,708.54 66.52,780.61"/>
    </edge>
    <edge id="321" from="281" to="320" name="Lindenallee" priority="3" type="highway.residential">
        <lane id="321_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="77.16" shape="932.99,705.06 1006.71,727.86"/>
    </edge>
    <edge id="322" from="318" to="320" name="Eichenallee" priority="10" type="highway.tertiary">
        <lane id="322_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="80.52" shape="962.89,810.57 1005.58,742.29"/>
    </edge>
    <edge id="324" from="318" to="323" name="Kastanienring" priority="11" type="highway.secondary">
        <lane id="324_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="63.56" shape="968.85,818.07 1032.40,817.45"/>
        <lane id="324_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="63.56" shape="968.88,821.27 1032.43,820.65"/>
    </edge>
    <edge id="327" from="318" to="325" name="Ulmenring" priority="3" type="highway.residential" shape="957.01,822.98 974.47,881.66 1007.86,932.99">
        <lane id="327_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="99.72" shape="961.85,833.62 975.94,880.98 1003.37,923.15"/>
    </edge>
    <edge id="328" from="291" to="325" name="Pappelring" priority="10" type="highway.tertiary">
        <lane id="328_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="67.25" shape="989.24,1020.82 1002.01,954.79"/>
    </edge>
    <edge id="331" from="291" to="329" name="Eichenring" priority="3" type="highway.residential" shape="989.14,1029.77 1016.22,1024.13 1043.70,1027.46">
        <lane id="331_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="40.23" shape="997.44,1026.41 1016.15,1022.51 1037.11,1025.05"/>
    </edge>
    <edge id="333" from="296" to="300" name="Lindenring" priority="10" type="highway.tertiary" shape="1062.46,52.03 1053.75,124.25 1077.20,193.12">
        <lane id="333_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="129.69" shape="1063.39,57.68 1055.38,124.08 1075.63,183.54"/>
    </edge>
    <edge id="334" from="300" to="302" name="Buchenstrasse" priority="11" type="highway.secondary">
        <lane id="334_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="69.74" shape="1071.72,205.10 1021.62,253.61"/>
        <lane id="334_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="69.74" shape="1069.50,202.80 1019.39,251.31"/>
    </edge>
    <edge id="337" from="335" to="309" name="Rosenweg" priority="3" type="highway.residential" shape="1123.47,372.36 1075.18,430.40 1053.96,502.77">
        <lane id="337_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="141.46" shape="1124.70,373.38 1076.62,431.17 1057.97,494.78"/>
    </edge>
    <edge id="338" from="309" to="315" name="Eichenweg" priority="10" type="highway.tertiary">
        <lane id="338_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="103.91" shape="1059.27,511.10 1100.16,606.62"/>
    </edge>
    <edge id="340" from="315" to="320" name="Birkengasse" priority="3" type="highway.residential" shape="1102.48,616.10 1045.46,664.22 1014.03,731.80">
        <lane id="340_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="130.40" shape="1094.92,624.57 1046.76,665.21 1018.35,726.31"/>
    </edge>
    <edge id="342" from="320" to="323" name="Erlenweg" priority="10" type="highway.tertiary" shape="1014.03,731.80 1018.84,780.31 1043.91,822.14">
        <lane id="342_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="70.13" shape="1016.94,744.95 1020.40,779.80 1038.45,809.91"/>
    </edge>
    <edge id="343" from="323" to="325" name="Lindenallee" priority="3" type="highway.residential">
        <lane id="343_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="94.04" shape="1041.77,833.88 1012.69,923.31"/>
    </edge>
    <edge id="345" from="325" to="329" name="Eichenstrasse" priority="3" type="highway.residential" shape="1007.86,932.99 1015.64,984.05 1043.70,1027.46">
        <lane id="345_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="73.31" shape="1012.83,955.01 1017.17,983.47 1041.34,1020.86"/>
    </edge>
    <edge id="35" from="26" to="33" name="Tannenstrasse" priority="10" type="highway.tertiary" shape="19.46,700.23 84.52,694.70 149.18,703.80">
        <lane id="35_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="108.10" shape="31.77,697.58 84.56,693.09 139.14,700.77"/>
    </edge>
    <edge id="37" from="31" to="36" name="Birkenallee" priority="3" type="highway.residential">
        <lane id="37_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="99.70" shape="62.86,803.25 7.39,886.09"/>
    </edge>
    <edge id="39" from="31" to="33" name="Lindenstrasse" priority="3" type="highway.residential" shape="69.89,789.87 108.07,745.50 149.18,703.80">
        <lane id="39_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="94.87" shape="76.48,779.75 106.89,744.42 140.77,710.05"/>
    </edge>
    <edge id="41" from="31" to="40" name="Ulmenstrasse" priority="11" type="highway.secondary">
        <lane id="41_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="94.93" shape="78.28,801.52 104.84,892.67"/>
        <lane id="41_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="94.93" shape="75.21,802.42 101.76,893.56"/>
    </edge>
    <edge id="44" from="36" to="42" name="Rosenring" priority="10" type="highway.tertiary" shape="0.00,894.26 30.29,944.44 56.35,996.92">
        <lane id="44_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="99.46" shape="6.02,901.13 31.69,943.67 53.83,988.25"/>
    </edge>
    <edge id="46" from="36" to="40" name="Eschenstrasse" priority="3" type="highway.residential" shape="0.00,894.26 53.22,888.27 103.73,906.03">
        <lane id="46_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="82.77" shape="10.65,891.45 53.41,886.64 90.90,899.82"/>
    </edge>
    <edge id="48" from="42" to="40" name="Eschenweg" priority="3" type="highway.residential" shape="56.35,996.92 90.17,956.73 103.73,906.03">
        <lane id="48_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="80.27" shape="62.96,986.58 88.72,955.97 99.12,917.08"/>
    </edge>
    <edge id="5" from="1" to="4" name="Lindenallee" priority="3" type="highway.residential">
        <lane id="5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="122.97" shape="55.63,49.25 172.97,12.47"/>
    </edge>
    <edge id="51" from="42" to="49" name="Erlenring" priority="10" type="highway.tertiary" shape="56.35,996.92 119.92,988.99 183.97,987.99">
        <lane id="51_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="102.62" shape="68.22,993.83 119.81,987.39 170.43,986.60"/>
    </edge>
    <edge id="53" from="4" to="52" name="Rosenring" priority="11" type="highway.secondary">
        <lane id="53_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="103.86" shape="181.43,6.78 277.70,45.75"/>
        <lane id="53_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="103.86" shape="180.23,9.75 276.50,48.72"/>
    </edge>
    <edge id="54" from="8" to="16" name="Lindenstrasse" priority="11" type="highway.secondary">
        <lane id="54_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="67.27" shape="213.50,185.10 194.78,249.71"/>
        <lane id="54_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="67.27" shape="210.43,184.21 191.71,248.82"/>
    </edge>
    <edge id="56" from="8" to="55" name="Tannenallee" priority="11" type="highway.secondary">
        <lane id="56_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="104.16" shape="224.30,159.89 322.10,124.06"/>
        <lane id="56_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="104.16" shape="225.40,162.89 323.20,127.07"/>
    </edge>
    <edge id="58" from="8" to="57" name="Buchenring" priority="11" type="highway.secondary">
        <lane id="58_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="79.28" shape="227.07,176.99 281.12,234.99"/>
        <lane id="58_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="79.28" shape="224.73,179.18 278.78,237.17"/>
    </edge>
    <edge id="59" from="16" to="19" name="Ahornallee" priority="3" type="highway.residential">
        <lane id="59_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="59.30" shape="192.89,277.22 210.07,333.98"/>
    </edge>
    <edge id="60" from="16" to="57" name="Eschenstrasse" priority="11" type="highway.secondary">
        <lane id="60_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="72.90" shape="199.35,255.18 271.85,247.56"/>
        <lane id="60_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="72.90" shape="199.68,258.36 272.18,250.75"/>
    </edge>
    <edge id="62" from="19" to="57" name="Nelkenring" priority="3" type="highway.residential" shape="211.03,342.67 260.36,305.30 289.09,250.58">
        <lane id="62_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="96.23" shape="220.36,333.59 259.11,304.24 281.25,262.08"/>
    </edge>
    <edge id="65" from="19" to="63" name="Tannenstrasse" priority="11" type="highway.secondary" shape="211.03,342.67 262.48,366.74 318.24,377.71">
        <lane id="65_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="91.33" shape="223.02,342.98 263.98,362.14 308.84,370.97"/>
        <lane id="65_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="91.33" shape="221.66,345.88 262.98,365.21 308.22,374.11"/>
    </edge>
    <edge id="67" from="22" to="29" name="Eschengasse" priority="3" type="highway.residential" shape="125.50,495.63 163.25,524.68 202.35,551.88">
        <lane id="67_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="67.40" shape="136.46,502.04 164.20,523.39 190.79,541.89"/>
    </edge>
    <edge id="69" from="22" to="68" name="Erlenring" priority="3" type="highway.residential">
        <lane id="69_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="87.68" shape="137.99,493.32 225.53,488.34"/>
    </edge>
    <edge id="7" from="2" to="6" name="Ulmenallee" priority="10" type="highway.tertiary">
        <lane id="7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="79.92" shape="78.99,167.71 36.35,235.31"/>
    </edge>
    <edge id="70" from="29" to="68" name="Buchenstrasse" priority="3" type="highway.residential">
        <lane id="70_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="53.35" shape="204.49,544.39 229.34,497.19"/>
    </edge>
    <edge id="72" from="29" to="71" name="Buchenallee" priority="3" type="highway.residential">
        <lane id="72_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="112.61" shape="212.63,554.30 317.06,596.44"/>
    </edge>
    <edge id="75" from="33" to="73" name="Erlenallee" priority="3" type="highway.residential" shape="149.18,703.80 190.10,704.06 230.81,708.24">
        <lane id="75_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="65.65" shape="154.54,702.23 190.19,702.46 220.04,705.53"/>
    </edge>
    <edge id="77" from="76" to="73" name="Eichenstrasse" priority="11" type="highway.secondary">
        <lane id="77_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="84.71" shape="200.03,804.70 221.93,722.86"/>
        <lane id="77_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="84.71" shape="203.12,805.53 225.02,723.69"/>
    </edge>
    <edge id="80" from="76" to="78" name="Birkenstrasse" priority="3" type="highway.residential" shape="199.61,824.85 237.16,791.36 283.83,772.48">
        <lane id="80_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="68.96" shape="213.87,809.99 236.30,789.98 272.36,775.39"/>
    </edge>
    <edge id="82" from="76" to="81" name="Birkenallee" priority="11" type="highway.secondary">
        <lane id="82_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="114.76" shape="206.93,827.53 267.56,924.96"/>
        <lane id="82_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="114.76" shape="204.21,829.22 264.84,926.65"/>
    </edge>
    <edge id="84" from="40" to="49" name="Erlenweg" priority="11" type="highway.secondary" shape="103.73,906.03 152.36,938.72 183.97,987.99">
        <lane id="84_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="97.15" shape="114.36,907.39 155.86,935.29 181.68,975.52"/>
        <lane id="84_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="97.15" shape="112.57,910.05 153.53,937.58 178.98,977.25"/>
    </edge>
    <edge id="85" from="49" to="81" name="Eichenweg" priority="3" type="highway.residential">
        <lane id="85_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="78.74" shape="191.82,980.94 257.69,937.80"/>
    </edge>
    <edge id="88" from="49" to="86" name="Kiefernstrasse" priority="3" type="highway.residential" shape="183.97,987.99 249.97,1014.45 320.92,1019.63">
        <lane id="88_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="121.31" shape="193.98,990.28 250.33,1012.87 310.77,1017.28"/>
    </edge>
    <edge id="89" from="52" to="55" name="Eschenstrasse" priority="3" type="highway.residential">
        <lane id="89_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="65.75" shape="289.95,60.87 327.02,115.17"/>
    </edge>
    <edge id="91" from="52" to="90" name="Nelkenweg" priority="11" type="highway.secondary">
        <lane id="91_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="79.07" shape="286.58,44.88 354.32,4.09"/>
        <lane id="91_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="79.07" shape="288.23,47.62 355.97,6.83"/>
    </edge>
    <edge id="92" from="55" to="90" name="Ulmengasse" priority="3" type="highway.residential">
        <lane id="92_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="103.42" shape="333.71,114.83 363.88,15.91"/>
    </edge>
    <edge id="94" from="55" to="93" name="Pappelallee" priority="11" type="highway.secondary">
        <lane id="94_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="101.86" shape="340.42,123.00 437.91,152.51"/>
        <lane id="94_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="101.86" shape="339.50,126.06 436.98,155.58"/>
    </edge>
    <edge id="97" from="57" to="95" name="Fichtenweg" priority="3" type="highway.residential" shape="289.09,250.58 345.46,255.83 399.58,239.26">
        <lane id="97_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="90.71" shape="299.22,249.92 345.29,254.21 387.79,241.20"/>
    </edge>
    <edge id="99" from="63" to="68" name="Erlenallee" priority="10" type="highway.tertiary" shape="318.24,377.71 277.14,433.85 235.26,489.39">
        <lane id="99_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="121.11" shape="312.11,388.79 278.42,434.80 239.84,485.98"/>
    </edge>

    <junction id="1" type="priority" x="53.24" y="51.67" incLanes="-3_0 -5_0" intLanes=":1_0_0 :1_1_0" shape="50.85,55.35 57.06,53.83 55.15,47.72 52.12,49.36 51.21,50.52 50.69,51.91 50.57,53.51">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="100" type="right_before_left" x="409.19" y="373.26" incLanes="-133_0 -133_1 128_0 128_1 101_0 101_1 -130_0 -130_1" intLanes=":100_0_0 :100_1_0 :100_2_0 :100_2_1 :100_4_0 :100_5_0 :100_5_1 :100_7_0 :100_8_0 :100_9_0 :100_9_1 :100_11_0 :100_12_0 :100_13_0 :100_13_1 :100_15_0" shape="416.46,389.29 425.39,380.12 421.86,376.76 419.19,374.16 417.19,371.81 415.70,369.18 414.55,365.78 413.56,361.08 400.95,363.28 400.82,365.50 400.31,366.29 399.51,366.88 398.42,367.27 397.03,367.45 397.65,380.23 399.73,381.06 400.32,382.19 400.62,383.80 400.62,385.89 400.33,388.46 412.97,390.44 413.63,388.56 414.15,388.18 414.80,388.17 415.56,388.54">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1110000000000000" foes="1110100011100000" cont="0"/>
        <request index="2"  response="1110011100000000" foes="1110011111100000" cont="0"/>
        <request index="3"  response="1110011100000000" foes="1110011111100000" cont="0"/>
        <request index="4"  response="0000000000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000000000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000000000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110000000001110" foes="0110111000001110" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0110000000001100" cont="0"/>
        <request index="9"  response="0000000011110000" foes="1110000011111100" cont="0"/>
        <request index="10" response="0000000011110000" foes="1110000011111100" cont="0"/>
        <request index="11" response="0000000011100010" foes="1110000011100010" cont="0"/>
        <request index="12" response="0000000000000000" foes="0000000000000000" cont="0"/>
        <request index="13" response="0000111100000000" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100000000" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001100000" foes="0000111001101110" cont="0"/>
    </junction>
    <junction id="102" type="priority" x="388.67" y="504.05" incLanes="-134_0 -135_0 130_0 130_1 104_0" intLanes=":102_0_0 :102_1_0 :102_2_0 :102_3_0 :102_4_0 :102_5_0 :102_6_0 :102_7_0 :102_8_0 :102_9_0 :102_10_0 :102_11_0" shape="387.24,519.34 393.60,518.60 393.44,514.59 393.94,511.01 395.12,507.85 396.96,505.11 399.47,502.79 402.65,500.89 399.88,495.12 397.95,495.64 397.33,495.43 396.95,494.90 396.81,494.06 396.90,492.90 384.25,490.92 383.55,496.51 383.02,504.23 382.47,507.62 381.26,511.56 379.04,516.68 384.81,519.45">
        <request index="0"  response="000100000000" foes="000100010000" cont="0"/>
        <request index="1"  response="110100000000" foes="110100110000" cont="0"/>
        <request index="2"  response="110011000000" foes="110011110000" cont="0"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="010110000110" foes="010110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000000" foes="110000110011" cont="0"/>
        <request index="9"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="10" response="000111000000" foes="000111100110" cont="0"/>
        <request index="11" response="000110011000" foes="000110011110" cont="0"/>
    </junction>
    <junction id="105" type="priority" x="397.88" y="582.63" incLanes="-139_0 134_0 106_0 106_1 -136_0" intLanes=":105_0_0 :105_1_0 :105_2_0 :105_3_0 :105_4_0 :105_5_0 :105_6_0 :105_7_0 :105_8_0 :105_9_0 :105_10_0 :105_11_0" shape="403.18,592.91 407.83,588.52 405.16,585.65 403.25,583.37 401.92,581.28 401.03,579.00 400.41,576.12 399.88,572.25 393.53,572.99 393.03,575.37 392.18,576.36 390.92,577.22 389.27,577.95 387.20,578.54 390.10,591.01 392.23,590.95 392.94,591.33 393.41,591.97 393.64,592.90 393.64,594.09 400.02,594.66 400.55,592.39 401.02,591.89 401.61,591.81 402.33,592.15">
        <request index="0"  response="000100000000" foes="000100010000" cont="0"/>
        <request index="1"  response="110100000000" foes="110100110000" cont="0"/>
        <request index="2"  response="110011000000" foes="110011110000" cont="0"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="010110000110" foes="010110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000000" foes="110000110011" cont="0"/>
        <request index="9"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="10" response="000111000000" foes="000111100110" cont="0"/>
        <request index="11" response="000110011000" foes="000110011110" cont="0"/>
    </junction>
    <junction id="107" type="priority" x="388.42" y="688.46" incLanes="-141_0 -142_0 136_0 108_0" intLanes=":107_0_0 :107_1_0 :107_12_0 :107_3_0 :107_4_0 :107_5_0 :107_6_0 :107_7_0 :107_13_0 :107_9_0 :107_10_0 :107_11_0" shape="388.40,696.62 394.29,694.13 393.99,691.90 394.39,690.96 395.15,690.14 396.29,689.43 397.79,688.83 395.85,682.73 393.80,682.58 393.16,681.77 392.76,680.48 392.61,678.71 392.71,676.46 386.33,675.89 385.87,677.75 385.46,678.08 384.95,678.01 384.32,677.54 383.57,676.67 378.46,680.52 380.91,683.73 382.74,686.12 384.17,688.14 385.44,690.25 386.78,692.93">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000011000000" foes="110011110000" cont="1"/>
        <request index="3"  response="100010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="100110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="011110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000011" foes="110000110011" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110000110" foes="000110011110" cont="0"/>
    </junction>
    <junction id="11" type="priority" x="119.42" y="348.34" incLanes="-21_0 -18_0 -18_1 12_0 -15_0" intLanes=":11_0_0 :11_1_0 :11_2_0 :11_3_0 :11_4_0 :11_5_0 :11_6_0 :11_7_0 :11_8_0 :11_9_0 :11_10_0 :11_10_1 :11_12_0" shape="136.22,352.25 136.49,345.85 134.61,345.47 134.26,345.08 134.30,344.56 134.73,343.90 135.55,343.11 127.30,333.32 124.38,335.64 121.85,337.34 119.70,338.42 117.93,338.90 116.55,338.76 115.55,338.01 110.46,341.89 111.93,343.99 113.00,345.90 113.66,347.63 113.91,349.19 113.77,350.56 113.22,351.75 118.51,355.36 121.61,353.35 124.21,352.71 127.52,352.31 131.52,352.16">
        <request index="0"  response="0000000010000" foes="0000100010000" cont="0"/>
        <request index="1"  response="1111000110000" foes="1111100110000" cont="0"/>
        <request index="2"  response="1110010110000" foes="1110010110000" cont="0"/>
        <request index="3"  response="0000000000000" foes="1000010000000" cont="0"/>
        <request index="4"  response="0000000000000" foes="1000110000111" cont="0"/>
        <request index="5"  response="0000000000000" foes="0111110000110" cont="0"/>
        <request index="6"  response="0000000000000" foes="0110000000000" cont="0"/>
        <request index="7"  response="0000000111000" foes="1110000111100" cont="0"/>
        <request index="8"  response="0000000110011" foes="1110000110011" cont="0"/>
        <request index="9"  response="0000000100000" foes="0000000100010" cont="0"/>
        <request index="10" response="0000111100000" foes="0000111100110" cont="0"/>
        <request index="11" response="0000111100000" foes="0000111100110" cont="0"/>
        <request index="12" response="0000110011000" foes="0000110011110" cont="0"/>
    </junction>
    <junction id="110" type="priority" x="420.56" y="773.29" incLanes="-146_0 -144_0 141_0 111_0" intLanes=":110_0_0 :110_1_0 :110_2_0 :110_3_0 :110_4_0 :110_12_0 :110_6_0 :110_7_0 :110_8_0 :110_9_0 :110_10_0 :110_11_0" shape="426.06,778.49 428.08,772.42 426.27,770.32 425.90,768.33 425.89,765.71 426.24,762.46 426.95,758.58 420.69,757.25 418.59,757.37 412.52,759.41 413.50,762.66 414.07,765.32 414.21,767.39 413.93,768.87 413.22,769.75 412.10,770.04 412.06,776.44 415.09,776.45 417.34,776.49 419.20,776.64 421.02,776.98 423.19,777.57">
        <request index="0"  response="000000010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110111110000" foes="110111110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000000" foes="100110000111" cont="0"/>
        <request index="5"  response="011000000000" foes="011110000110" cont="1"/>
        <request index="6"  response="010000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110011" foes="110000110111" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000000000000" foes="000111100110" cont="0"/>
        <request index="11" response="000000011000" foes="000110011110" cont="0"/>
    </junction>
    <junction id="113" type="priority" x="365.30" y="940.59" incLanes="-147_0 -149_0 114_0 115_0 115_1" intLanes=":113_0_0 :113_1_0 :113_2_0 :113_3_0 :113_4_0 :113_5_0 :113_6_0 :113_7_0 :113_8_0 :113_9_0 :113_10_0 :113_11_0" shape="369.09,953.89 374.67,950.75 373.41,948.29 372.62,946.22 372.29,944.55 372.43,943.27 373.03,942.39 374.10,941.90 372.70,935.65 368.58,936.51 365.50,936.99 362.92,937.15 360.33,937.07 357.20,936.82 352.99,936.49 352.53,942.87 354.46,943.53 354.89,944.20 354.96,945.11 354.67,946.25 354.01,947.62 365.17,953.89 366.48,952.34 367.13,952.14 367.79,952.34 368.44,952.92">
        <request index="0"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="1"  response="111000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011000000" foes="110011110000" cont="0"/>
        <request index="3"  response="100000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="100000000110" foes="100110000110" cont="0"/>
        <request index="5"  response="011000000110" foes="011110000110" cont="0"/>
        <request index="6"  response="010000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110010" foes="110000110010" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000000000000" foes="000111100110" cont="0"/>
        <request index="11" response="000000000000" foes="000110011110" cont="0"/>
    </junction>
    <junction id="116" type="priority" x="426.96" y="1050.50" incLanes="-154_0 -151_0 -151_1 147_0 117_0" intLanes=":116_0_0 :116_1_0 :116_2_0 :116_3_0 :116_4_0 :116_5_0 :116_6_0 :116_7_0 :116_8_0 :116_9_0 :116_10_0 :116_11_0" shape="439.98,1051.60 438.95,1045.29 437.01,1044.80 436.56,1043.86 436.45,1042.46 436.69,1040.60 437.28,1038.28 425.01,1034.62 424.16,1036.36 423.67,1036.62 423.13,1036.48 422.54,1035.93 421.91,1034.97 416.33,1038.10 417.45,1040.25 418.13,1041.94 418.38,1043.17 418.19,1043.95 417.56,1044.27 416.50,1044.12 414.71,1050.27 419.93,1051.74 423.89,1052.64 427.22,1053.03 430.58,1052.95 434.62,1052.46">
        <request index="0"  response="000000010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110010110000" foes="110010110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000000" foes="100110000111" cont="0"/>
        <request index="5"  response="000000000000" foes="011110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="7"  response="000000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000110011" foes="110000110011" cont="0"/>
        <request index="9"  response="000000100000" foes="000000100010" cont="0"/>
        <request index="10" response="000110100000" foes="000110100110" cont="0"/>
        <request index="11" response="000110011000" foes="000110011110" cont="0"/>
    </junction>
    <junction id="118" type="priority" x="505.72" y="20.30" incLanes="-157_0 120_0" intLanes=":118_0_0 :118_1_0" shape="506.05,23.50 505.95,17.10 504.93,23.41 505.34,23.48 505.49,23.49 505.64,23.50 505.81,23.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="122" type="right_before_left" x="564.39" y="130.09" incLanes="-160_0 123_0 -159_0" intLanes=":122_0_0 :122_1_0 :122_2_0 :122_3_0 :122_4_0 :122_5_0" shape="569.78,126.85 564.15,123.80 561.71,126.10 559.61,127.21 556.92,128.30 553.65,129.37 549.79,130.40 551.32,136.62 553.18,136.42 553.57,136.65 553.60,137.10 553.26,137.77 552.56,138.66 557.35,142.89 560.27,139.68 562.49,137.34 564.28,135.37 565.91,133.28 567.65,130.61">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="0"/>
    </junction>
    <junction id="124" type="priority" x="510.05" y="228.50" incLanes="-162_0 159_0 126_0 129_0" intLanes=":124_0_0 :124_1_0 :124_2_0 :124_3_0 :124_4_0 :124_12_0 :124_6_0 :124_7_0 :124_8_0 :124_9_0 :124_10_0 :124_11_0" shape="516.74,233.13 518.02,226.86 516.00,225.89 515.43,225.08 515.15,224.05 515.17,222.80 515.49,221.33 509.35,219.53 507.96,221.13 506.78,221.22 505.28,220.83 503.46,219.97 501.32,218.63 497.70,223.90 499.09,225.20 499.18,225.70 498.86,226.09 498.14,226.37 497.02,226.55 497.64,232.92 501.70,232.49 504.74,232.14 507.24,231.96 509.74,232.02 512.74,232.39">
        <request index="0"  response="000000010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011110000" foes="110011110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000000" foes="100110000111" cont="0"/>
        <request index="5"  response="011000000000" foes="011110000110" cont="1"/>
        <request index="6"  response="010000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110011" foes="110000110011" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000000000000" foes="000111100110" cont="0"/>
        <request index="11" response="000000011000" foes="000110011110" cont="0"/>
    </junction>
    <junction id="13" type="priority" x="43.05" y="430.64" incLanes="-24_0 -24_1 15_0" intLanes=":13_0_0 :13_1_0 :13_1_1" shape="48.65,441.14 54.94,429.99 53.35,428.62 53.11,427.89 53.23,427.14 53.72,426.35 54.58,425.53 50.59,420.53 46.11,424.64 43.29,428.47 42.13,432.04 42.64,435.35 44.82,438.38">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="131" type="priority" x="471.93" y="464.12" incLanes="-170_0 164_0 133_0 133_1 135_0" intLanes=":131_0_0 :131_1_0 :131_12_0 :131_3_0 :131_4_0 :131_5_0 :131_6_0 :131_7_0 :131_13_0 :131_9_0 :131_10_0 :131_11_0" shape="473.17,471.45 478.41,467.77 477.73,464.83 478.15,462.94 479.07,460.77 480.49,458.32 482.42,455.60 477.32,451.73 475.80,453.09 475.11,453.20 474.46,452.93 473.86,452.28 473.31,451.25 461.57,456.35 462.48,458.72 463.01,460.77 463.15,462.49 462.91,463.88 462.28,464.94 461.27,465.68 464.04,471.45 466.19,470.54 468.09,470.00 469.74,469.81 471.13,470.00 472.28,470.54">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="110100110000" cont="0"/>
        <request index="2"  response="000011000000" foes="110011110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="010110000110" foes="010110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000011" foes="110000110011" cont="1"/>
        <request index="9"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110011110" foes="000110011110" cont="0"/>
    </junction>
    <junction id="137" type="priority" x="466.63" y="663.54" incLanes="-178_0 139_0 142_0 144_0" intLanes=":137_0_0 :137_1_0 :137_2_0 :137_3_0 :137_4_0 :137_5_0 :137_6_0 :137_7_0 :137_8_0 :137_9_0 :137_10_0 :137_11_0" shape="471.10,669.81 474.30,664.26 471.72,662.73 469.87,661.49 468.46,660.31 467.20,658.95 465.80,657.19 463.99,654.81 458.90,658.69 459.34,660.75 458.68,661.72 457.44,662.67 455.61,663.58 453.18,664.47 455.13,670.56 457.00,670.26 457.43,670.49 457.53,670.97 457.30,671.70 456.73,672.68 462.06,676.22 463.86,673.71 465.54,671.77 467.11,670.41 468.56,669.63 469.89,669.43">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011000000" foes="110011110000" cont="0"/>
        <request index="3"  response="100000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="100000000111" foes="100110000111" cont="0"/>
        <request index="5"  response="111000000110" foes="111110000110" cont="0"/>
        <request index="6"  response="010000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110011" foes="110000110011" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000000000000" foes="000111100110" cont="0"/>
        <request index="11" response="000000000000" foes="000110111110" cont="0"/>
    </junction>
    <junction id="145" type="priority" x="508.30" y="802.44" incLanes="-184_0 -184_1 -181_0 -179_0 -179_1 146_0" intLanes=":145_0_0 :145_1_0 :145_13_0 :145_3_0 :145_4_0 :145_5_0 :145_6_0 :145_7_0 :145_7_1 :145_14_0 :145_10_0 :145_11_0 :145_12_0" shape="505.54,813.15 517.50,808.58 517.54,806.42 518.31,805.58 519.57,804.91 521.33,804.40 523.59,804.06 522.92,797.69 520.96,797.56 520.50,797.18 520.38,796.59 520.61,795.79 521.18,794.79 510.57,787.63 508.42,790.64 506.42,793.02 504.58,794.79 502.91,795.92 501.40,796.44 500.06,796.33 498.04,802.40 500.60,804.17 501.86,805.74 503.10,807.75 504.33,810.23">
        <request index="0"  response="0000000000000" foes="0001000010000" cont="0"/>
        <request index="1"  response="0000000000000" foes="1101000110000" cont="0"/>
        <request index="2"  response="0000111000000" foes="1100111110000" cont="1"/>
        <request index="3"  response="0000110000000" foes="0000110000000" cont="0"/>
        <request index="4"  response="0001110000111" foes="1001110000111" cont="0"/>
        <request index="5"  response="0101110000110" foes="0101110000110" cont="0"/>
        <request index="6"  response="0000000000000" foes="0100000000100" cont="0"/>
        <request index="7"  response="0000000000000" foes="1100000111100" cont="0"/>
        <request index="8"  response="0000000000000" foes="1100000111100" cont="0"/>
        <request index="9"  response="0000000000011" foes="1100000110011" cont="1"/>
        <request index="10" response="0000000000000" foes="0000000000000" cont="0"/>
        <request index="11" response="0001111000110" foes="0001111100110" cont="0"/>
        <request index="12" response="0001110010110" foes="0001110010110" cont="0"/>
    </junction>
    <junction id="148" type="priority" x="438.65" y="924.17" incLanes="151_0 151_1 -186_0 -187_0 149_0" intLanes=":148_0_0 :148_1_0 :148_2_0 :148_3_0 :148_4_0 :148_5_0 :148_6_0 :148_7_0 :148_8_0 :148_9_0 :148_10_0 :148_11_0" shape="435.94,959.43 448.67,958.09 449.85,957.78 455.71,955.21 452.57,947.87 449.88,941.16 447.82,935.39 446.59,930.86 446.38,927.87 447.38,926.72 446.90,920.34 442.70,920.67 439.61,920.99 437.07,921.34 434.55,921.82 431.50,922.48 427.40,923.41 428.80,929.65 431.70,933.29 432.92,937.93 434.01,944.03 435.01,951.30">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000000000000" foes="110011110000" cont="0"/>
        <request index="3"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="4"  response="000000000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011000000110" foes="011110000110" cont="0"/>
        <request index="6"  response="000000000100" foes="010000000100" cont="0"/>
        <request index="7"  response="000000110100" foes="110000110100" cont="0"/>
        <request index="8"  response="000000110011" foes="110000110011" cont="0"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110010110" foes="000110010110" cont="0"/>
    </junction>
    <junction id="152" type="priority" x="508.05" y="1042.65" incLanes="-190_0 186_0 154_0" intLanes=":152_0_0 :152_1_0 :152_2_0 :152_3_0 :152_4_0 :152_5_0" shape="513.70,1045.79 513.63,1039.39 510.83,1038.65 509.33,1037.71 507.77,1036.39 506.14,1034.68 504.45,1032.59 499.35,1036.45 500.24,1038.23 500.16,1038.87 499.71,1039.34 498.92,1039.63 497.76,1039.76 497.95,1046.16">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="0"/>
    </junction>
    <junction id="155" type="right_before_left" x="615.15" y="36.23" incLanes="-192_0 157_0 160_0" intLanes=":155_0_0 :155_1_0 :155_2_0 :155_3_0 :155_4_0 :155_5_0" shape="620.58,41.14 622.36,34.99 608.60,30.81 606.67,36.92 608.58,37.98 609.06,38.70 609.22,39.55 609.06,40.53 608.59,41.64 614.22,44.68 616.04,42.22 617.07,41.47 618.16,41.04 619.33,40.93">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="0"/>
    </junction>
    <junction id="16" type="priority" x="186.41" y="261.36" incLanes="-59_0 -60_0 -60_1 54_0 54_1 18_0 18_1" intLanes=":16_0_0 :16_1_0 :16_2_0 :16_3_0 :16_4_0 :16_4_1 :16_6_0 :16_7_0 :16_8_0 :16_9_0 :16_9_1 :16_11_0 :16_11_1 :16_15_0 :16_16_0" shape="188.29,278.62 194.42,276.76 193.79,273.83 193.82,271.38 194.50,269.40 195.85,267.89 197.86,266.87 200.52,266.31 199.18,253.58 197.10,253.39 196.48,252.94 196.14,252.25 196.09,251.32 196.32,250.16 184.02,246.60 182.33,252.37 180.98,256.61 179.73,260.06 178.30,263.44 176.43,267.49 173.85,272.92 185.42,278.40 186.50,276.82 186.99,276.65 187.46,276.89 187.89,277.55">
        <request index="0"  response="000011000000000" foes="000011000110000" cont="0"/>
        <request index="1"  response="111111000000000" foes="111111001110000" cont="0"/>
        <request index="2"  response="110000100000000" foes="110000101110000" cont="0"/>
        <request index="3"  response="100000100000000" foes="100000100000000" cont="0"/>
        <request index="4"  response="100011100000111" foes="100011100000111" cont="0"/>
        <request index="5"  response="100011100000111" foes="100011100000111" cont="0"/>
        <request index="6"  response="011111100000110" foes="011111100000110" cont="0"/>
        <request index="7"  response="000000000000000" foes="000000000000000" cont="0"/>
        <request index="8"  response="000000000000000" foes="110000001111100" cont="0"/>
        <request index="9"  response="000000000000000" foes="110000001110011" cont="0"/>
        <request index="10" response="000000000000000" foes="110000001110011" cont="0"/>
        <request index="11" response="000000000000000" foes="000000001000010" cont="0"/>
        <request index="12" response="000000000000000" foes="000000001000010" cont="0"/>
        <request index="13" response="000011100000000" foes="000011101000110" cont="1"/>
        <request index="14" response="000011100000000" foes="000011100111110" cont="1"/>
    </junction>
    <junction id="161" type="priority" x="618.31" y="250.56" incLanes="-200_0 -200_1 -201_0 194_0 162_0" intLanes=":161_0_0 :161_1_0 :161_2_0 :161_3_0 :161_4_0 :161_5_0 :161_6_0 :161_7_0 :161_8_0 :161_9_0 :161_10_0 :161_11_0" shape="615.42,262.06 627.55,257.98 627.29,255.90 627.60,255.19 628.20,254.71 629.09,254.44 630.27,254.40 630.62,248.01 627.32,247.46 626.40,246.94 625.95,246.25 625.99,245.40 626.52,244.39 621.27,240.73 619.73,242.61 618.02,244.05 616.16,245.06 614.14,245.65 611.95,245.80 609.60,245.52 608.32,251.79 610.85,253.29 612.06,254.76 613.22,256.71 614.34,259.14">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000000000000" foes="110011110000" cont="0"/>
        <request index="3"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="4"  response="000000000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011000000110" foes="011110000110" cont="0"/>
        <request index="6"  response="000000000100" foes="010000000100" cont="0"/>
        <request index="7"  response="000000110100" foes="110000110100" cont="0"/>
        <request index="8"  response="000000110011" foes="110000110011" cont="0"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110010110" foes="000110010110" cont="0"/>
    </junction>
    <junction id="163" type="priority" x="560.88" y="346.99" incLanes="-168_0 -166_0 -164_0" intLanes=":163_0_0 :163_1_0 :163_2_0 :163_3_0 :163_4_0 :163_5_0" shape="562.61,357.05 568.26,354.04 567.66,352.10 567.85,351.45 568.36,351.00 569.21,350.76 570.37,350.73 570.74,344.34 567.08,344.38 563.70,344.93 560.59,345.99 557.75,347.56 555.18,349.63 552.89,352.22 557.99,356.09 559.58,354.78 560.35,354.74 561.12,355.10 561.87,355.87">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="0"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="165" type="priority" x="652.43" y="352.17" incLanes="-205_0 -203_0 200_0 200_1 166_0" intLanes=":165_0_0 :165_1_0 :165_2_0 :165_3_0 :165_4_0 :165_5_0 :165_6_0 :165_7_0 :165_8_0 :165_9_0 :165_10_0 :165_11_0" shape="662.44,355.76 662.69,349.37 660.99,348.59 660.87,347.70 661.22,346.47 662.07,344.91 663.39,343.01 658.30,339.14 656.81,340.49 656.16,340.59 655.58,340.29 655.06,339.61 654.60,338.54 642.47,342.61 643.13,345.87 642.96,346.98 642.46,347.76 641.62,348.19 640.46,348.29 640.10,354.68">
        <request index="0"  response="000100000000" foes="000100010000" cont="0"/>
        <request index="1"  response="110100000000" foes="110100110000" cont="0"/>
        <request index="2"  response="110011000000" foes="110011110000" cont="0"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="010110000110" foes="010110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000000" foes="110000110011" cont="0"/>
        <request index="9"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="10" response="000111000000" foes="000111100110" cont="0"/>
        <request index="11" response="000110011000" foes="000110011110" cont="0"/>
    </junction>
    <junction id="167" type="priority" x="623.44" y="464.36" incLanes="-206_0 -209_0 168_0 172_0 172_1" intLanes=":167_0_0 :167_1_0 :167_2_0 :167_3_0 :167_4_0 :167_5_0 :167_6_0 :167_7_0 :167_8_0 :167_9_0 :167_10_0 :167_11_0" shape="620.87,485.97 627.27,485.79 627.21,480.13 627.41,475.47 627.86,471.83 628.56,469.20 629.51,467.57 630.71,466.96 630.17,460.58 627.06,460.08 625.62,459.25 624.26,458.03 622.98,456.42 621.77,454.43 616.12,457.44 616.02,461.42 614.95,464.62 613.20,468.64 610.77,473.46 607.66,479.10 618.77,485.45">
        <request index="0"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="1"  response="111000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011000000" foes="110011110000" cont="0"/>
        <request index="3"  response="100000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="100000000110" foes="100110000110" cont="0"/>
        <request index="5"  response="011000000110" foes="011110000110" cont="0"/>
        <request index="6"  response="010000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110010" foes="110000110010" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000000000000" foes="000111100110" cont="0"/>
        <request index="11" response="000000000000" foes="000110011110" cont="0"/>
    </junction>
    <junction id="169" type="priority" x="544.59" y="567.51" incLanes="-175_0 -172_0 -172_1 170_0" intLanes=":169_0_0 :169_1_0 :169_2_0 :169_3_0 :169_4_0 :169_5_0" shape="561.56,570.09 561.32,563.70 559.42,563.47 559.03,563.10 559.03,562.57 559.40,561.88 560.16,561.02 551.12,551.96 548.62,554.29 546.44,556.01 544.57,557.10 543.02,557.56 541.78,557.41 540.85,556.63 535.62,560.31 538.38,563.49 541.77,566.05 545.78,567.99 550.41,569.31 555.67,570.01">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="101000" foes="101000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000000" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="0"/>
    </junction>
    <junction id="173" type="priority" x="626.34" y="563.29" incLanes="-213_0 -213_1 -211_0 206_0 175_0" intLanes=":173_0_0 :173_12_0 :173_13_0 :173_3_0 :173_4_0 :173_5_0 :173_6_0 :173_7_0 :173_8_0 :173_9_0 :173_10_0 :173_11_0" shape="634.14,572.59 638.13,560.43 636.32,559.40 635.95,558.75 635.94,557.99 636.29,557.15 637.00,556.20 632.24,551.93 630.60,553.30 630.01,553.38 629.58,553.06 629.30,552.33 629.19,551.20 622.79,551.39 622.59,554.13 621.82,556.41 620.47,558.24 618.55,559.61 616.06,560.52 612.99,560.98 613.42,567.36 617.95,567.27 621.27,567.66 623.97,568.46 626.62,569.59 629.82,570.99">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000000000" foes="111100110000" cont="1"/>
        <request index="2"  response="110000000000" foes="110011110000" cont="1"/>
        <request index="3"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="4"  response="100000000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011000000110" foes="011110000110" cont="0"/>
        <request index="6"  response="010000000100" foes="010000000100" cont="0"/>
        <request index="7"  response="110000110100" foes="110000110100" cont="0"/>
        <request index="8"  response="110000110011" foes="110000110011" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000000000000" foes="000111100110" cont="0"/>
        <request index="11" response="000000000000" foes="000110010110" cont="0"/>
    </junction>
    <junction id="176" type="priority" x="566.05" y="716.89" incLanes="-215_0 -215_1 178_0 179_0 179_1" intLanes=":176_0_0 :176_0_1 :176_2_0 :176_3_0 :176_3_1 :176_5_0 :176_6_0 :176_7_0 :176_7_1" shape="571.54,727.32 577.81,716.16 573.77,714.17 570.61,713.09 567.87,712.49 565.12,711.93 561.89,710.97 557.75,709.17 554.89,714.90 556.52,716.43 556.76,717.44 556.62,718.63 556.10,719.99 555.21,721.51 565.82,728.67 567.45,727.05 568.37,726.68 569.36,726.60 570.41,726.81">
        <request index="0" response="000000000" foes="000100000" cont="0"/>
        <request index="1" response="000000000" foes="000100000" cont="0"/>
        <request index="2" response="111000000" foes="111100000" cont="0"/>
        <request index="3" response="110000000" foes="110000000" cont="0"/>
        <request index="4" response="110000000" foes="110000000" cont="0"/>
        <request index="5" response="110000111" foes="110000111" cont="0"/>
        <request index="6" response="000000000" foes="000000100" cont="0"/>
        <request index="7" response="000000000" foes="000111100" cont="0"/>
        <request index="8" response="000000000" foes="000111100" cont="0"/>
    </junction>
    <junction id="180" type="priority" x="648.01" y="787.82" incLanes="-217_0 215_0 215_1 181_0" intLanes=":180_0_0 :180_1_0 :180_2_0 :180_3_0 :180_4_0 :180_5_0" shape="658.12,783.35 653.95,778.50 651.71,779.23 650.43,778.84 649.05,777.94 647.55,776.55 645.95,774.65 635.80,782.45 636.72,784.26 636.64,784.94 636.20,785.46 635.41,785.83 634.27,786.04 634.93,792.41 640.29,791.85 644.35,791.29 647.63,790.43 650.66,789.02 653.99,786.75">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="101000" foes="101000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000000" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="0"/>
    </junction>
    <junction id="182" type="priority" x="567.26" y="914.47" incLanes="-218_0 -221_0 184_0 184_1 187_0" intLanes=":182_0_0 :182_1_0 :182_1_1 :182_3_0 :182_4_0 :182_5_0 :182_6_0 :182_7_0 :182_8_0 :182_9_0 :182_10_0 :182_11_0 :182_12_0" shape="570.81,926.37 576.27,923.02 575.53,921.24 575.66,920.72 576.12,920.44 576.92,920.42 578.04,920.63 579.68,914.45 575.87,913.18 573.28,911.72 571.44,909.94 569.92,907.71 568.27,904.91 566.03,901.42 555.49,908.68 556.31,910.55 556.20,911.23 555.74,911.74 554.93,912.09 553.78,912.28 554.26,918.66 557.86,918.64 561.12,919.14 564.04,920.16 566.64,921.71 568.89,923.78">
        <request index="0"  response="0001000000000" foes="0001000100000" cont="0"/>
        <request index="1"  response="1111000000000" foes="1111001100000" cont="0"/>
        <request index="2"  response="1111000000000" foes="1111001100000" cont="0"/>
        <request index="3"  response="1100110000000" foes="1100111100000" cont="0"/>
        <request index="4"  response="0000100000000" foes="1000100000000" cont="0"/>
        <request index="5"  response="0001100001111" foes="1001100001111" cont="0"/>
        <request index="6"  response="1101100001110" foes="1101100001110" cont="0"/>
        <request index="7"  response="0000000000000" foes="0100000001000" cont="0"/>
        <request index="8"  response="0000000000000" foes="1100001111000" cont="0"/>
        <request index="9"  response="0000000000000" foes="1100001100111" cont="0"/>
        <request index="10" response="0000000000000" foes="0000000000110" cont="0"/>
        <request index="11" response="0001110000000" foes="0001111001110" cont="0"/>
        <request index="12" response="0001100110000" foes="0001101111110" cont="0"/>
    </junction>
    <junction id="188" type="priority" x="637.72" y="1029.21" incLanes="-224_0 -222_0 218_0 190_0" intLanes=":188_0_0 :188_12_0 :188_13_0 :188_3_0 :188_4_0 :188_5_0 :188_6_0 :188_7_0 :188_8_0 :188_9_0 :188_10_0 :188_11_0" shape="647.17,1032.98 647.55,1026.59 645.58,1026.09 645.12,1025.59 645.01,1024.91 645.24,1024.07 645.82,1023.05 640.54,1019.44 638.82,1021.22 638.01,1021.51 637.23,1021.39 636.49,1020.86 635.77,1019.93 630.32,1023.28 631.14,1025.41 631.04,1026.24 630.59,1026.90 629.80,1027.40 628.66,1027.74 629.91,1034.02 633.53,1033.32 636.23,1032.89 638.48,1032.68 640.74,1032.65 643.48,1032.76">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000000000" foes="111100110000" cont="1"/>
        <request index="2"  response="110000000000" foes="110011110000" cont="1"/>
        <request index="3"  response="100000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="100000000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011000000110" foes="011110000110" cont="0"/>
        <request index="6"  response="010000000100" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111100" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110011" foes="110000110011" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000000000000" foes="000111100110" cont="0"/>
        <request index="11" response="000000000000" foes="000110011110" cont="0"/>
    </junction>
    <junction id="19" type="priority" x="211.03" y="342.67" incLanes="-65_0 -65_1 -62_0 59_0 21_0" intLanes=":19_0_0 :19_12_0 :19_13_0 :19_3_0 :19_4_0 :19_5_0 :19_6_0 :19_7_0 :19_8_0 :19_9_0 :19_10_0 :19_11_0" shape="218.27,353.12 223.70,341.53 222.04,340.32 221.78,339.65 221.89,338.95 222.39,338.20 223.26,337.42 219.40,332.32 217.34,333.75 215.58,334.68 214.13,335.13 212.98,335.08 212.14,334.55 211.60,333.52 205.48,335.37 205.51,338.13 204.83,339.22 203.69,340.10 202.08,340.78 200.01,341.27 201.07,347.58 204.87,347.21 207.67,347.50 209.94,348.36 212.15,349.65 214.77,351.28">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000000000" foes="111100110000" cont="1"/>
        <request index="2"  response="110000000000" foes="110011110000" cont="1"/>
        <request index="3"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="4"  response="100000000111" foes="100110000111" cont="0"/>
        <request index="5"  response="111000000110" foes="111110000110" cont="0"/>
        <request index="6"  response="010000000100" foes="010000000100" cont="0"/>
        <request index="7"  response="110000110100" foes="110000110100" cont="0"/>
        <request index="8"  response="110000110011" foes="110000110011" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000000000000" foes="000111100110" cont="0"/>
        <request index="11" response="000000000000" foes="000110110110" cont="0"/>
    </junction>
    <junction id="191" type="priority" x="720.06" y="66.73" incLanes="-225_0 -227_0 192_0 195_0" intLanes=":191_0_0 :191_1_0 :191_2_0 :191_3_0 :191_4_0 :191_5_0 :191_6_0 :191_12_0 :191_13_0 :191_9_0 :191_10_0 :191_11_0" shape="723.30,76.24 728.39,72.36 727.22,70.15 727.20,69.27 727.55,68.55 728.27,67.98 729.37,67.56 727.73,61.38 724.80,62.15 722.56,62.66 720.68,62.87 718.80,62.77 716.58,62.33 713.67,61.54 711.88,67.69 713.76,68.91 714.19,69.89 714.28,71.11 714.02,72.58 713.43,74.28 719.33,76.76 720.46,75.06 721.10,74.78 721.78,74.89 722.52,75.38">
        <request index="0"  response="000100010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111100110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011110000" foes="110011110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000000" foes="100110000111" cont="0"/>
        <request index="5"  response="000000000000" foes="011110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000111000" foes="110000111100" cont="1"/>
        <request index="8"  response="000000110000" foes="110000110011" cont="1"/>
        <request index="9"  response="000000100000" foes="000000100010" cont="0"/>
        <request index="10" response="000111100000" foes="000111100110" cont="0"/>
        <request index="11" response="000110011000" foes="000110011110" cont="0"/>
    </junction>
    <junction id="193" type="priority" x="680.27" y="161.75" incLanes="-199_0 -197_0 -195_0 -194_0" intLanes=":193_0_0 :193_1_0 :193_2_0 :193_3_0 :193_4_0 :193_12_0 :193_6_0 :193_7_0 :193_8_0 :193_9_0 :193_10_0 :193_11_0" shape="679.93,173.15 686.12,171.54 685.72,169.34 685.76,167.49 686.23,165.99 687.13,164.84 688.47,164.04 690.24,163.58 689.35,157.25 687.33,157.14 686.77,156.74 686.52,156.10 686.58,155.22 686.94,154.11 681.03,151.64 679.39,155.52 678.09,158.36 676.90,160.65 675.55,162.84 673.80,165.43 671.38,168.89 676.63,172.56 678.02,171.16 678.60,171.06 679.11,171.36 679.56,172.06">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000000000000" foes="110011110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000111" foes="100110000111" cont="0"/>
        <request index="5"  response="000000000110" foes="011110000110" cont="1"/>
        <request index="6"  response="000000000100" foes="010000000100" cont="0"/>
        <request index="7"  response="000000111100" foes="110000111100" cont="0"/>
        <request index="8"  response="000000110011" foes="110000110011" cont="0"/>
        <request index="9"  response="000000100010" foes="000000100010" cont="0"/>
        <request index="10" response="000111100110" foes="000111100110" cont="0"/>
        <request index="11" response="000110011110" foes="000110011110" cont="0"/>
    </junction>
    <junction id="196" type="priority" x="781.81" y="147.52" incLanes="-230_0 -228_0 225_0 197_0" intLanes=":196_0_0 :196_12_0 :196_13_0 :196_3_0 :196_4_0 :196_5_0 :196_6_0 :196_7_0 :196_8_0 :196_9_0 :196_10_0 :196_11_0" shape="790.64,149.30 789.59,142.98 787.52,142.57 786.90,141.72 786.56,140.45 786.50,138.75 786.72,136.63 780.40,135.65 779.79,137.50 779.33,137.82 778.78,137.76 778.12,137.29 777.36,136.43 772.28,140.32 773.87,143.04 774.03,144.05 773.77,144.83 773.09,145.36 771.98,145.67 772.87,152.00">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000000000" foes="111100110000" cont="1"/>
        <request index="2"  response="110000000000" foes="110011110000" cont="1"/>
        <request index="3"  response="100000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="100000000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011000000110" foes="011110000110" cont="0"/>
        <request index="6"  response="010000000100" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111100" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110011" foes="110000110011" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000000000000" foes="000111100110" cont="0"/>
        <request index="11" response="000000000000" foes="000110011110" cont="0"/>
    </junction>
    <junction id="198" type="priority" x="704.57" y="255.17" incLanes="-231_0 199_0 201_0 203_0" intLanes=":198_0_0 :198_1_0 :198_2_0 :198_3_0 :198_12_0 :198_13_0 :198_6_0 :198_7_0 :198_8_0 :198_9_0 :198_10_0 :198_11_0" shape="705.43,269.45 711.57,267.65 705.56,246.26 699.36,247.87 699.48,250.00 699.12,250.72 698.48,251.22 697.57,251.49 696.38,251.53 696.04,257.92 697.96,259.05 698.31,260.37 698.26,262.17 697.80,264.47 696.94,267.27 702.98,269.39 703.84,267.72 704.25,267.51 704.65,267.74 705.04,268.38">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000000000000" foes="110011110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000111" foes="100110000111" cont="1"/>
        <request index="5"  response="000000000110" foes="011110000110" cont="1"/>
        <request index="6"  response="010000000100" foes="010000000100" cont="0"/>
        <request index="7"  response="010000111100" foes="110000111100" cont="0"/>
        <request index="8"  response="010000110011" foes="110000110011" cont="0"/>
        <request index="9"  response="000000100010" foes="000000100010" cont="0"/>
        <request index="10" response="000000100110" foes="000111100110" cont="0"/>
        <request index="11" response="000110011110" foes="000110011110" cont="0"/>
    </junction>
    <junction id="2" type="priority" x="80.37" y="162.53" incLanes="-10_0 3_0 -7_0" intLanes=":2_0_0 :2_1_0 :2_2_0 :2_3_0 :2_4_0 :2_6_0" shape="87.36,164.70 86.40,158.37 84.29,158.29 83.47,157.90 82.80,157.28 82.28,156.44 81.91,155.37 75.70,156.89 76.16,160.07 76.13,161.50 75.91,162.82 75.51,164.04 74.93,165.15 80.34,168.57 81.99,166.76 83.08,166.05 84.33,165.47 85.76,165.02">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="1"/>
    </junction>
    <junction id="204" type="priority" x="733.97" y="355.36" incLanes="-235_0 231_0 205_0 -232_0" intLanes=":204_0_0 :204_12_0 :204_13_0 :204_3_0 :204_4_0 :204_5_0 :204_6_0 :204_7_0 :204_8_0 :204_9_0 :204_10_0 :204_11_0" shape="742.87,351.33 738.47,346.68 736.73,347.79 736.01,347.79 735.39,347.42 734.86,346.69 734.44,345.60 728.30,347.40 728.59,349.93 728.28,350.80 727.66,351.41 726.75,351.75 725.52,351.83 725.27,358.22 727.33,358.72 727.89,359.26 728.15,360.01 728.11,360.94 727.75,362.08 733.67,364.51 735.01,361.34 736.12,359.02 737.23,357.20 738.57,355.55 740.38,353.71">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000000000" foes="111100110000" cont="1"/>
        <request index="2"  response="110000000000" foes="110011110000" cont="1"/>
        <request index="3"  response="100000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="100000000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011000000110" foes="011110000110" cont="0"/>
        <request index="6"  response="010000000100" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111100" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110011" foes="110000110011" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000000000000" foes="000111100110" cont="0"/>
        <request index="11" response="000000000000" foes="000110011110" cont="0"/>
    </junction>
    <junction id="207" type="priority" x="686.42" y="471.16" incLanes="-238_0 232_0 209_0 211_0" intLanes=":207_0_0 :207_1_0 :207_2_0 :207_3_0 :207_4_0 :207_12_0 :207_6_0 :207_7_0 :207_8_0 :207_9_0 :207_10_0 :207_13_0" shape="694.55,474.99 695.04,468.61 692.99,468.03 692.43,467.45 692.17,466.69 692.22,465.74 692.57,464.60 686.65,462.17 685.00,464.83 683.97,465.63 682.80,466.06 681.51,466.14 680.08,465.85 678.19,471.97 680.13,473.03 680.64,473.76 680.86,474.64 680.76,475.65 680.37,476.79 686.20,479.43 688.11,476.75 689.39,475.86 690.90,475.27 692.62,474.98">
        <request index="0"  response="000000010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011110000" foes="110011110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000000" foes="100110000111" cont="0"/>
        <request index="5"  response="011000000000" foes="111110000110" cont="1"/>
        <request index="6"  response="010000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110011" foes="110000110011" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000000000000" foes="000111100110" cont="0"/>
        <request index="11" response="000000111000" foes="000110111110" cont="1"/>
    </junction>
    <junction id="212" type="priority" x="739.20" y="600.34" incLanes="-243_0 -241_0 213_0 213_1 -240_0 -240_1" intLanes=":212_0_0 :212_1_0 :212_1_1 :212_3_0 :212_4_0 :212_5_0 :212_5_1 :212_7_0 :212_8_0 :212_9_0 :212_10_0 :212_11_0 :212_12_0 :212_14_0" shape="749.45,603.12 749.18,596.72 746.92,596.41 746.34,595.92 746.11,595.22 746.25,594.29 746.75,593.15 741.13,590.10 739.35,591.81 738.07,592.20 736.55,592.27 734.77,592.03 732.74,591.48 728.74,603.64 730.83,604.78 731.54,605.58 732.03,606.53 732.29,607.63 732.33,608.89 745.11,609.58 745.74,606.06 746.36,604.82 747.19,603.91 748.22,603.34">
        <request index="0"  response="00000000000000" foes="00000001100000" cont="0"/>
        <request index="1"  response="11110000000000" foes="11110011100000" cont="0"/>
        <request index="2"  response="11110000000000" foes="11110011100000" cont="0"/>
        <request index="3"  response="11001100000000" foes="11001111100000" cont="0"/>
        <request index="4"  response="10001000000000" foes="10001000000000" cont="0"/>
        <request index="5"  response="10011000001111" foes="10011000001111" cont="0"/>
        <request index="6"  response="10011000001111" foes="10011000001111" cont="0"/>
        <request index="7"  response="01011000001110" foes="01011000001110" cont="0"/>
        <request index="8"  response="00000000000000" foes="01000000001000" cont="0"/>
        <request index="9"  response="00000000000000" foes="11000011111000" cont="0"/>
        <request index="10" response="00000000000000" foes="11000011100110" cont="0"/>
        <request index="11" response="00000000000000" foes="00000000000110" cont="0"/>
        <request index="12" response="00011100000000" foes="00011110001110" cont="0"/>
        <request index="13" response="00011000000000" foes="00011001111110" cont="1"/>
    </junction>
    <junction id="216" type="priority" x="723.51" y="722.95" incLanes="-245_0 -248_0 240_0 240_1 217_0" intLanes=":216_0_0 :216_1_0 :216_12_0 :216_3_0 :216_4_0 :216_5_0 :216_6_0 :216_7_0 :216_13_0 :216_9_0 :216_10_0 :216_11_0" shape="723.59,732.66 729.61,730.50 729.47,728.48 729.97,727.84 730.85,727.44 732.11,727.29 733.75,727.38 734.50,721.03 732.38,720.33 731.72,719.69 731.32,718.87 731.19,717.85 731.32,716.64 718.78,714.09 718.28,717.15 718.00,719.55 717.67,721.54 717.01,723.33 715.75,725.15 713.60,727.24 717.77,732.10 720.33,730.52 721.37,730.39 722.27,730.71 723.00,731.46">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="110100110000" cont="0"/>
        <request index="2"  response="000111000000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="010110000110" foes="010110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000011" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110011110" foes="000110011110" cont="0"/>
    </junction>
    <junction id="219" type="priority" x="691.02" y="951.44" incLanes="-257_0 -258_0 -258_1 221_0 222_0" intLanes=":219_0_0 :219_1_0 :219_2_0 :219_3_0 :219_4_0 :219_5_0 :219_6_0 :219_7_0 :219_8_0 :219_9_0 :219_10_0 :219_12_0" shape="694.87,962.63 700.14,958.99 699.29,957.00 699.36,956.17 699.78,955.43 700.52,954.81 701.60,954.28 697.08,942.31 694.04,943.61 691.72,944.76 689.75,945.63 687.77,946.08 685.42,945.97 682.35,945.18 680.32,951.25 683.19,952.70 683.94,953.57 684.25,954.54 684.10,955.60 683.49,956.76 688.77,960.38 690.46,959.16 691.43,959.29 692.49,959.91 693.64,961.03">
        <request index="0"  response="000000010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110010110000" foes="110010110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000000" foes="100110000111" cont="0"/>
        <request index="5"  response="011000000000" foes="011110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="7"  response="110000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110011" foes="110000110011" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000000000000" foes="000110100110" cont="0"/>
        <request index="11" response="000000011000" foes="000110011110" cont="1"/>
    </junction>
    <junction id="22" type="priority" x="125.50" y="495.63" incLanes="-67_0 -69_0 24_0 24_1 28_0" intLanes=":22_0_0 :22_1_0 :22_12_0 :22_3_0 :22_4_0 :22_5_0 :22_6_0 :22_7_0 :22_13_0 :22_9_0 :22_10_0 :22_11_0" shape="133.53,505.85 137.43,500.78 136.12,499.40 136.06,498.89 136.39,498.51 137.13,498.25 138.26,498.11 137.89,491.72 135.69,491.75 133.69,491.56 131.91,491.16 130.33,490.55 128.95,489.73 127.79,488.69 118.41,497.40 119.82,499.46 120.23,500.58 120.43,501.74 120.43,502.96 120.24,504.23 126.47,505.67 127.71,503.70 128.75,503.48 130.07,503.77 131.66,504.55">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="110100110000" cont="0"/>
        <request index="2"  response="000011000000" foes="110011110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="110110000110" foes="110110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000011" foes="110000110011" cont="1"/>
        <request index="9"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110011110" foes="000110111110" cont="0"/>
    </junction>
    <junction id="223" type="priority" x="749.50" y="1035.91" incLanes="-260_0 257_0 224_0" intLanes=":223_0_0 :223_6_0 :223_2_0 :223_3_0 :223_4_0 :223_5_0" shape="753.38,1040.50 755.32,1034.40 752.76,1033.42 751.02,1032.38 749.79,1031.15 748.76,1029.65 747.64,1027.76 746.11,1025.39 740.85,1029.03 741.67,1030.83 741.56,1031.44 741.10,1031.85 740.29,1032.06 739.13,1032.08 738.75,1038.47 741.90,1038.62 744.26,1038.70 746.19,1038.81 748.10,1039.08 750.37,1039.61">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="226" type="priority" x="797.41" y="46.13" incLanes="-262_0 -264_0 227_0 228_0" intLanes=":226_0_0 :226_1_0 :226_2_0 :226_3_0 :226_4_0 :226_5_0 :226_6_0 :226_7_0 :226_8_0 :226_9_0 :226_10_0 :226_11_0" shape="801.42,58.41 806.82,54.98 806.01,53.15 806.12,52.62 806.56,52.34 807.33,52.32 808.45,52.55 810.18,46.39 805.57,45.07 802.06,44.15 799.10,43.66 796.14,43.67 792.62,44.20 787.99,45.33 789.64,51.51 791.66,51.78 792.25,52.62 792.56,53.94 792.59,55.74 792.34,58.01 798.67,58.99 799.25,57.17 799.66,56.87 800.16,56.97 800.75,57.49">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000000000000" foes="110011110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011000000110" foes="011110000110" cont="0"/>
        <request index="6"  response="000000000100" foes="010000000100" cont="0"/>
        <request index="7"  response="000000111100" foes="110000111100" cont="0"/>
        <request index="8"  response="000000110011" foes="110000110011" cont="0"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110011110" foes="000110011110" cont="0"/>
    </junction>
    <junction id="229" type="right_before_left" x="858.62" y="134.76" incLanes="-265_0 262_0 230_0" intLanes=":229_0_0 :229_1_0 :229_2_0 :229_3_0 :229_4_0 :229_5_0" shape="866.31,132.94 862.44,127.85 860.26,128.65 859.14,128.45 858.00,127.85 856.83,126.84 855.63,125.43 850.51,129.26 851.40,131.12 851.32,131.83 850.88,132.40 850.10,132.83 848.96,133.12 850.01,139.43 853.73,138.82 856.53,138.29 858.78,137.64 860.90,136.66 863.27,135.17">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="0"/>
    </junction>
    <junction id="233" type="priority" x="817.73" y="286.54" incLanes="-268_0 -270_0 235_0" intLanes=":233_0_0 :233_1_0 :233_2_0 :233_3_0 :233_4_0 :233_6_0" shape="817.60,295.30 823.59,293.05 823.13,290.58 823.36,289.61 823.89,288.84 824.73,288.24 825.87,287.83 824.34,281.62 820.89,282.49 818.34,283.25 816.30,284.07 814.37,285.12 812.15,286.59 809.23,288.64 812.93,293.87 814.90,293.00 815.73,293.07 816.45,293.47 817.08,294.22">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="1"/>
    </junction>
    <junction id="236" type="priority" x="813.05" y="464.51" incLanes="-277_0 271_0 238_0 241_0" intLanes=":236_0_0 :236_1_0 :236_2_0 :236_3_0 :236_4_0 :236_5_0 :236_6_0 :236_7_0 :236_8_0 :236_9_0 :236_10_0 :236_11_0" shape="816.54,472.77 821.16,468.35 819.13,465.61 818.63,464.31 818.47,463.06 818.66,461.85 819.20,460.70 813.76,457.31 811.26,459.89 809.47,460.96 807.32,461.88 804.82,462.66 801.95,463.29 803.11,469.58 805.08,469.57 805.58,469.92 805.75,470.50 805.60,471.32 805.13,472.38 810.75,475.43 812.74,472.67 813.71,472.00 814.66,471.79 815.61,472.05">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000000000000" foes="110011110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011000000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000100" foes="010000000100" cont="0"/>
        <request index="7"  response="000000111100" foes="110000111100" cont="0"/>
        <request index="8"  response="000000110011" foes="110000110011" cont="0"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="0"/>
    </junction>
    <junction id="242" type="priority" x="892.98" y="593.95" incLanes="-282_0 -280_0 -278_0 -278_1 243_0" intLanes=":242_0_0 :242_1_0 :242_12_0 :242_3_0 :242_4_0 :242_5_0 :242_6_0 :242_7_0 :242_13_0 :242_9_0 :242_10_0 :242_11_0" shape="892.07,602.72 898.24,601.03 898.37,598.89 899.07,598.14 900.19,597.61 901.73,597.30 903.69,597.20 903.72,590.80 901.54,590.35 900.82,589.79 900.34,589.02 900.11,588.02 900.11,586.80 887.38,585.55 886.63,588.60 885.97,589.68 885.12,590.47 884.08,590.97 882.84,591.17 883.11,597.56 885.43,597.62 887.42,598.00 889.08,598.70 890.41,599.72 891.40,601.06">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="110100110000" cont="0"/>
        <request index="2"  response="000011000000" foes="110011110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="010110000110" foes="010110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000011" foes="110000110011" cont="1"/>
        <request index="9"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110011110" foes="000110011110" cont="0"/>
    </junction>
    <junction id="244" type="right_before_left" x="763.04" y="833.33" incLanes="-256_0 -253_0 -250_0 245_0" intLanes=":244_0_0 :244_1_0 :244_2_0 :244_3_0 :244_4_0 :244_5_0 :244_6_0 :244_7_0 :244_8_0 :244_9_0 :244_10_0 :244_11_0" shape="760.53,840.80 766.90,840.20 767.22,837.93 767.80,837.10 768.66,836.46 769.80,836.02 771.23,835.77 770.62,829.40 768.58,828.06 768.01,826.19 767.75,823.53 767.79,820.08 768.14,815.82 761.78,815.14 760.00,815.35 753.98,817.51 755.80,822.35 757.23,825.93 758.36,828.91 759.23,831.94 759.93,835.68">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011000000" foes="110011110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011000000110" foes="011110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000110011" foes="110000110011" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000111000000" foes="000111100110" cont="0"/>
        <request index="11" response="000110011000" foes="000110011110" cont="0"/>
    </junction>
    <junction id="246" type="priority" x="788.86" y="729.92" incLanes="-283_0 -284_0 248_0 250_0" intLanes=":246_0_0 :246_1_0 :246_2_0 :246_3_0 :246_4_0 :246_5_0 :246_6_0 :246_12_0 :246_13_0 :246_9_0 :246_10_0 :246_11_0" shape="790.26,742.35 796.22,740.03 795.42,737.66 795.00,735.67 794.96,734.06 795.31,732.84 796.04,732.01 797.15,731.56 795.92,725.28 792.77,725.88 790.42,726.25 788.46,726.42 786.49,726.41 784.11,726.25 780.92,725.95 780.31,732.32 782.20,733.34 782.57,734.42 782.56,735.88 782.16,737.72 781.38,739.95 787.32,742.34 788.31,740.69 788.80,740.48 789.29,740.69 789.77,741.32">
        <request index="0"  response="000100010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111100110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011110000" foes="110011110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000000" foes="100110000111" cont="0"/>
        <request index="5"  response="000000000000" foes="011110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000111000" foes="110000111100" cont="1"/>
        <request index="8"  response="000000110000" foes="110000110011" cont="1"/>
        <request index="9"  response="000000100000" foes="000000100010" cont="0"/>
        <request index="10" response="000111100000" foes="000111100110" cont="0"/>
        <request index="11" response="000110011000" foes="000110011110" cont="0"/>
    </junction>
    <junction id="25" type="priority" x="106.87" y="576.56" incLanes="-30_0 -30_1 -28_0 -27_0" intLanes=":25_0_0 :25_6_0 :25_2_0 :25_3_0 :25_4_0 :25_5_0" shape="119.06,580.02 115.85,567.63 113.80,567.75 113.17,567.40 112.81,566.79 112.71,565.89 112.88,564.73 106.64,563.30 105.63,567.76 104.81,571.08 103.94,573.77 102.75,576.32 100.99,579.22 98.41,582.98 103.64,586.68 105.90,583.95 107.98,582.37 110.12,581.56 112.52,581.16 115.43,580.77">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="000000" foes="000000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001010" cont="0"/>
    </junction>
    <junction id="251" type="right_before_left" x="829.25" y="833.85" incLanes="-288_0 283_0 253_0 -285_0" intLanes=":251_0_0 :251_1_0 :251_2_0 :251_3_0 :251_4_0 :251_5_0 :251_6_0 :251_7_0 :251_8_0 :251_9_0 :251_10_0 :251_11_0" shape="831.42,843.20 836.82,839.76 834.81,836.59 833.36,834.21 832.26,832.20 831.30,830.12 830.24,827.54 828.87,824.04 822.91,826.36 823.27,828.38 823.00,829.05 822.43,829.48 821.55,829.68 820.38,829.65 819.68,836.01 821.74,836.64 822.25,837.20 822.42,837.92 822.23,838.81 821.70,839.86 827.11,843.26 828.55,841.73 829.27,841.53 829.99,841.71 830.70,842.27">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011000000" foes="110011110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011000000110" foes="011110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000110011" foes="110000110011" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000111000000" foes="000111100110" cont="0"/>
        <request index="11" response="000110011000" foes="000110011110" cont="0"/>
    </junction>
    <junction id="254" type="priority" x="775.36" y="919.58" incLanes="-289_0 -289_1 285_0 256_0 258_0 258_1" intLanes=":254_0_0 :254_0_1 :254_14_0 :254_15_0 :254_4_0 :254_5_0 :254_6_0 :254_7_0 :254_8_0 :254_9_0 :254_10_0 :254_11_0 :254_12_0 :254_12_1" shape="785.40,927.03 786.69,914.30 784.72,913.70 784.24,913.15 784.10,912.43 784.30,911.55 784.84,910.51 779.43,907.10 777.98,908.83 777.40,909.04 776.91,908.82 776.52,908.17 776.22,907.07 769.93,908.28 770.16,911.81 769.87,913.19 769.31,914.30 768.47,915.16 767.36,915.76 771.88,927.74 774.61,926.81 776.70,926.34 778.49,926.23 780.31,926.38 782.50,926.68">
        <request index="0"  response="00000000000000" foes="00001000100000" cont="0"/>
        <request index="1"  response="00000000000000" foes="00001000100000" cont="0"/>
        <request index="2"  response="11110000000000" foes="11111001100000" cont="1"/>
        <request index="3"  response="11100000000000" foes="11100111100000" cont="1"/>
        <request index="4"  response="11000000000000" foes="11000000000000" cont="0"/>
        <request index="5"  response="11000000001111" foes="11001100001111" cont="0"/>
        <request index="6"  response="00110000001100" foes="00111100001100" cont="0"/>
        <request index="7"  response="00100000001000" foes="00100000001000" cont="0"/>
        <request index="8"  response="11100001101000" foes="11100001101000" cont="0"/>
        <request index="9"  response="11100001100111" foes="11100001100111" cont="0"/>
        <request index="10" response="00000000000000" foes="00000001000100" cont="0"/>
        <request index="11" response="00000000000000" foes="00001111001100" cont="0"/>
        <request index="12" response="00000000000000" foes="00001100111100" cont="0"/>
        <request index="13" response="00000000000000" foes="00001100111100" cont="0"/>
    </junction>
    <junction id="259" type="priority" x="828.72" y="1061.08" incLanes="-292_0 -290_0 260_0" intLanes=":259_0_0 :259_1_0 :259_2_0 :259_3_0 :259_4_0 :259_5_0" shape="838.71,1062.39 837.48,1056.11 835.44,1056.12 834.86,1055.74 834.57,1055.11 834.57,1054.23 834.86,1053.09 828.81,1051.01 827.22,1054.25 826.28,1055.26 825.25,1055.87 824.12,1056.07 822.90,1055.87 820.96,1061.97 824.61,1063.06 827.39,1063.65 829.74,1063.83 832.12,1063.64 834.96,1063.14">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="0"/>
    </junction>
    <junction id="26" type="priority" x="19.46" y="700.23" incLanes="-32_0 -32_1 -35_0 27_0" intLanes=":26_0_0 :26_1_0 :26_2_0 :26_3_0 :26_4_0 :26_5_0" shape="19.00,712.46 30.15,706.19 29.51,704.21 29.68,703.49 30.18,702.94 31.01,702.56 32.18,702.36 31.64,695.98 28.79,695.88 28.02,695.52 27.69,694.95 27.80,694.18 28.35,693.19 23.13,689.50 20.38,693.87 18.45,698.02 17.35,701.95 17.07,705.67 17.62,709.18">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="000000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="0"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001010" foes="001010" cont="0"/>
    </junction>
    <junction id="263" type="priority" x="927.31" y="82.62" incLanes="-295_0 -295_1 -298_0 264_0 265_0" intLanes=":263_0_0 :263_1_0 :263_2_0 :263_3_0 :263_4_0 :263_5_0 :263_6_0 :263_7_0 :263_8_0 :263_9_0 :263_10_0 :263_11_0" shape="927.14,95.22 938.25,88.87 937.60,86.91 937.76,86.21 938.27,85.69 939.10,85.36 940.26,85.20 939.96,78.81 935.27,79.04 931.78,79.16 928.90,79.07 926.05,78.69 922.65,77.94 918.13,76.72 916.40,82.88 918.15,83.78 918.40,84.36 918.25,85.03 917.69,85.79 916.72,86.64 920.59,91.74 922.73,91.05 923.82,91.40 924.92,92.21 926.02,93.49">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000000000000" foes="110011110000" cont="0"/>
        <request index="3"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="4"  response="000000000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011000000110" foes="011110000110" cont="0"/>
        <request index="6"  response="000000000100" foes="010000000100" cont="0"/>
        <request index="7"  response="000000110100" foes="110000110100" cont="0"/>
        <request index="8"  response="000000110011" foes="110000110011" cont="0"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110010110" foes="000110010110" cont="0"/>
    </junction>
    <junction id="266" type="right_before_left" x="855.25" y="396.79" incLanes="-274_0 268_0 -271_0" intLanes=":266_0_0 :266_1_0 :266_2_0 :266_3_0 :266_4_0 :266_5_0" shape="859.59,401.39 861.38,395.24 859.30,394.34 858.48,393.74 857.81,393.03 857.29,392.22 856.91,391.30 850.80,393.18 851.10,395.31 850.99,396.39 850.72,397.49 850.27,398.60 849.65,399.73 855.08,403.11 856.29,401.78 857.01,401.40 857.80,401.20 858.66,401.20">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="0"/>
    </junction>
    <junction id="269" type="priority" x="930.08" y="258.87" incLanes="-305_0 299_0 270_0" intLanes=":269_0_0 :269_1_0 :269_2_0 :269_3_0 :269_4_0 :269_5_0" shape="940.33,262.37 940.52,255.97 938.57,255.56 938.14,255.10 938.06,254.47 938.35,253.68 938.99,252.71 933.96,248.76 932.32,250.99 931.10,252.76 930.00,254.17 928.71,255.28 926.93,256.19 924.36,256.98 925.89,263.20 928.90,262.52 931.15,262.17 933.03,262.06 934.94,262.11 937.24,262.24">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="0"/>
    </junction>
    <junction id="272" type="right_before_left" x="971.77" y="412.08" incLanes="-311_0 -308_0 274_0 -306_0" intLanes=":272_0_0 :272_1_0 :272_2_0 :272_3_0 :272_4_0 :272_5_0 :272_6_0 :272_7_0 :272_8_0 :272_9_0 :272_10_0 :272_11_0" shape="973.98,421.28 979.33,417.77 977.77,415.41 976.63,413.56 975.86,411.94 975.43,410.23 975.28,408.13 975.36,405.32 968.97,404.95 968.06,407.19 967.03,407.99 965.62,408.57 963.82,408.95 961.65,409.11 961.80,415.51 963.78,415.83 964.25,416.28 964.38,416.92 964.17,417.75 963.62,418.77 968.99,422.25 970.79,420.23 971.64,419.85 972.45,419.90 973.23,420.38">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011000000" foes="110011110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011000000110" foes="011110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000110011" foes="110000110011" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000111000000" foes="000111100110" cont="0"/>
        <request index="11" response="000110011000" foes="000110011110" cont="0"/>
    </junction>
    <junction id="275" type="priority" x="899.98" y="522.85" incLanes="-313_0 306_0 277_0 278_0 278_1" intLanes=":275_0_0 :275_1_0 :275_2_0 :275_3_0 :275_4_0 :275_4_1 :275_6_0 :275_7_0 :275_8_0 :275_9_0 :275_10_0 :275_11_0 :275_12_0" shape="909.28,531.43 912.29,525.78 909.99,524.43 908.24,523.12 907.04,521.85 906.39,520.63 906.29,519.45 906.74,518.31 901.37,514.83 899.16,516.81 897.72,517.24 896.07,517.30 894.19,516.98 892.09,516.30 889.74,522.25 891.72,524.02 892.32,525.49 892.68,527.36 892.78,529.62 892.62,532.27 905.36,533.53 905.97,531.53 906.54,531.01 907.28,530.82 908.19,530.96">
        <request index="0"  response="0000000000000" foes="0000000110000" cont="0"/>
        <request index="1"  response="1110000000000" foes="1111001110000" cont="0"/>
        <request index="2"  response="1100110000000" foes="1100111110000" cont="0"/>
        <request index="3"  response="1000000000000" foes="1000100000000" cont="0"/>
        <request index="4"  response="1000000000111" foes="1001100000111" cont="0"/>
        <request index="5"  response="1000000000111" foes="1001100000111" cont="0"/>
        <request index="6"  response="0110000000110" foes="0111100000110" cont="0"/>
        <request index="7"  response="0100000000000" foes="0100000000100" cont="0"/>
        <request index="8"  response="1100001111000" foes="1100001111100" cont="0"/>
        <request index="9"  response="1100001110010" foes="1100001110010" cont="0"/>
        <request index="10" response="0000000000000" foes="0000001000010" cont="0"/>
        <request index="11" response="0000000000000" foes="0001111000110" cont="0"/>
        <request index="12" response="0000000000000" foes="0001100111110" cont="0"/>
    </junction>
    <junction id="279" type="priority" x="989.67" y="594.43" incLanes="-317_0 -314_0 313_0 280_0" intLanes=":279_0_0 :279_1_0 :279_12_0 :279_3_0 :279_4_0 :279_5_0 :279_6_0 :279_7_0 :279_13_0 :279_9_0 :279_10_0 :279_11_0" shape="997.26,599.65 998.83,593.45 996.93,592.54 996.50,591.89 996.41,591.12 996.66,590.22 997.25,589.19 992.01,585.52 990.06,587.00 988.93,586.99 987.68,586.49 986.33,585.48 984.87,583.98 980.03,588.17 981.04,589.85 980.99,590.43 980.58,590.85 979.80,591.10 978.65,591.18 978.61,597.58 982.62,597.59 985.60,597.62 988.05,597.77 990.47,598.10 993.37,598.70">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000011000000" foes="110011110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="011110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000011" foes="110000110011" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110011110" foes="000110011110" cont="0"/>
    </junction>
    <junction id="281" type="priority" x="923.06" y="703.66" incLanes="-319_0 -321_0 282_0 284_0" intLanes=":281_0_0 :281_1_0 :281_2_0 :281_3_0 :281_4_0 :281_5_0 :281_6_0 :281_7_0 :281_8_0 :281_9_0 :281_10_0 :281_12_0" shape="922.69,714.06 928.85,712.31 928.66,710.30 928.98,709.72 929.57,709.41 930.44,709.39 931.57,709.64 933.47,703.53 931.05,702.64 928.97,701.58 927.25,700.35 925.88,698.95 924.85,697.38 924.18,695.63 918.00,697.32 918.16,699.55 917.82,700.41 917.20,701.09 916.31,701.61 915.14,701.95 916.37,708.23 919.03,708.49 920.16,709.26 921.14,710.44 921.99,712.04">
        <request index="0"  response="000100000000" foes="000100010000" cont="0"/>
        <request index="1"  response="111100000000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011000000" foes="110011110000" cont="0"/>
        <request index="3"  response="100010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="100110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="011110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000000" foes="110000110011" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000111000000" foes="000111100110" cont="0"/>
        <request index="11" response="000110000000" foes="000110011110" cont="1"/>
    </junction>
    <junction id="286" type="priority" x="874.08" y="929.58" incLanes="288_0 289_0 289_1 290_0" intLanes=":286_0_0 :286_1_0 :286_2_0 :286_3_0 :286_4_0 :286_5_0" shape="873.38,916.83 867.28,918.77 867.51,920.84 867.20,921.53 866.59,921.98 865.70,922.20 864.52,922.18 863.23,934.91 866.10,935.64 866.98,936.27 867.48,937.08 867.61,938.07 867.36,939.25 873.41,941.33 875.05,936.31 876.00,932.43 876.29,929.12 875.93,925.80 874.95,921.89">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="101000" foes="101000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000000" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="0"/>
    </junction>
    <junction id="29" type="priority" x="202.35" y="551.88" incLanes="-72_0 -70_0 67_0 30_0 30_1" intLanes=":29_0_0 :29_1_0 :29_12_0 :29_3_0 :29_4_0 :29_5_0 :29_6_0 :29_7_0 :29_8_0 :29_9_0 :29_10_0 :29_11_0" shape="210.83,558.75 213.23,552.82 211.33,551.93 209.89,550.98 208.91,549.98 208.39,548.92 208.33,547.80 208.73,546.63 203.07,543.65 200.98,544.88 199.30,544.65 197.19,543.86 194.66,542.50 191.71,540.58 188.05,545.83 189.45,547.21 189.55,547.80 189.25,548.31 188.56,548.75 187.46,549.12 190.67,561.51 194.93,560.16 198.18,558.82 200.91,557.75 203.60,557.21 206.75,557.46">
        <request index="0"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="1"  response="111000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="110000000000" foes="110011110000" cont="1"/>
        <request index="3"  response="100000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="100000000110" foes="100110000110" cont="0"/>
        <request index="5"  response="011000000110" foes="011110000110" cont="0"/>
        <request index="6"  response="010000000100" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111100" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110010" foes="110000110010" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000000000000" foes="000111100110" cont="0"/>
        <request index="11" response="000000000000" foes="000110011110" cont="0"/>
    </junction>
    <junction id="291" type="priority" x="989.14" y="1029.77" incLanes="-331_0 -328_0 292_0" intLanes=":291_0_0 :291_1_0 :291_2_0 :291_3_0 :291_4_0 :291_5_0" shape="998.42,1031.11 997.11,1024.84 995.02,1024.86 994.36,1024.47 993.97,1023.82 993.83,1022.91 993.95,1021.73 987.67,1020.51 987.18,1022.53 986.53,1024.23 985.74,1025.60 984.80,1026.66 983.72,1027.39 982.48,1027.81 983.71,1034.09">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="0"/>
    </junction>
    <junction id="293" type="priority" x="994.92" y="176.40" incLanes="-304_0 -301_0 295_0 295_1 -299_0" intLanes=":293_0_0 :293_1_0 :293_2_0 :293_3_0 :293_4_0 :293_5_0 :293_6_0 :293_7_0 :293_12_0 :293_9_0 :293_10_0 :293_11_0" shape="995.20,186.70 1001.23,184.54 1000.98,182.49 1001.35,181.87 1002.06,181.52 1003.11,181.43 1004.49,181.61 1005.76,175.34 1003.13,174.65 1001.30,173.82 999.94,172.76 998.75,171.42 997.41,169.71 995.61,167.57 986.07,176.11 987.28,178.11 987.45,179.13 987.34,180.15 986.95,181.19 986.26,182.23 991.30,186.19 992.87,184.80 993.55,184.69 994.17,184.97 994.72,185.64">
        <request index="0"  response="000100010000" foes="000100010000" cont="0"/>
        <request index="1"  response="110100110000" foes="110100110000" cont="0"/>
        <request index="2"  response="110011110000" foes="110011110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000000" foes="100110000111" cont="0"/>
        <request index="5"  response="000000000000" foes="010110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000110000" foes="110000110011" cont="1"/>
        <request index="9"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="10" response="000111100000" foes="000111100110" cont="0"/>
        <request index="11" response="000110011000" foes="000110011110" cont="0"/>
    </junction>
    <junction id="296" type="priority" x="1062.46" y="52.03" incLanes="298_0 -333_0" intLanes=":296_0_0 :296_1_0" shape="1056.15,51.21 1058.62,57.11 1064.98,57.88 1065.10,54.66 1064.58,52.28 1063.43,50.75 1061.64,50.06 1059.21,50.21">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="300" type="priority" x="1077.20" y="193.12" incLanes="333_0 301_0 -334_0 -334_1" intLanes=":300_0_0 :300_1_0 :300_2_0 :300_3_0 :300_4_0 :300_5_0" shape="1077.14,183.02 1071.08,185.09 1070.89,187.01 1070.00,187.51 1068.58,187.71 1066.64,187.61 1064.16,187.21 1062.89,193.48 1064.75,194.23 1065.11,194.77 1065.09,195.42 1064.70,196.18 1063.93,197.06 1072.84,206.25 1075.51,203.14 1077.40,199.72 1078.51,196.00 1078.83,191.98 1078.38,187.65">
        <request index="0" response="000000" foes="000000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="0"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100010" foes="100010" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="302" type="priority" x="1006.97" y="261.11" incLanes="334_0 334_1 304_0 305_0 308_0" intLanes=":302_0_0 :302_12_0 :302_13_0 :302_3_0 :302_4_0 :302_5_0 :302_6_0 :302_7_0 :302_8_0 :302_9_0 :302_10_0 :302_11_0" shape="1022.73,254.76 1013.83,245.57 1012.26,246.67 1011.73,246.65 1011.38,246.26 1011.20,245.50 1011.19,244.35 1004.81,243.97 1004.39,248.20 1003.72,251.65 1002.78,254.32 1001.58,256.21 1000.11,257.32 998.38,257.66 998.20,264.06 1000.06,264.96 1000.39,266.03 1000.33,267.51 999.86,269.40 999.00,271.70 1004.89,274.20 1007.34,269.18 1009.70,265.80 1012.19,263.37 1018.47,258.54">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000000000" foes="111100110000" cont="1"/>
        <request index="2"  response="110000000000" foes="110011110000" cont="1"/>
        <request index="3"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="4"  response="100000000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011000000110" foes="011110000110" cont="0"/>
        <request index="6"  response="010000000100" foes="010000000100" cont="0"/>
        <request index="7"  response="110000110100" foes="110000110100" cont="0"/>
        <request index="8"  response="110000110011" foes="110000110011" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000000000000" foes="000111100110" cont="0"/>
        <request index="11" response="000000000000" foes="000110010110" cont="0"/>
    </junction>
    <junction id="309" type="priority" x="1053.96" y="502.77" incLanes="-338_0 337_0 311_0 314_0" intLanes=":309_0_0 :309_1_0 :309_12_0 :309_3_0 :309_4_0 :309_5_0 :309_6_0 :309_7_0 :309_13_0 :309_9_0 :309_10_0 :309_11_0" shape="1054.85,512.99 1060.74,510.47 1059.45,507.41 1058.60,505.03 1058.19,502.97 1058.20,500.88 1058.64,498.42 1059.51,495.23 1053.36,493.43 1052.39,495.28 1051.74,495.68 1050.98,495.73 1050.11,495.42 1049.13,494.76 1045.11,499.74 1047.18,502.38 1047.52,503.85 1047.40,505.43 1046.80,507.12 1045.74,508.91 1050.98,512.59 1052.43,511.18 1053.10,511.05 1053.72,511.31 1054.31,511.96">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000111000000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="011110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000011" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110011110" foes="000110011110" cont="0"/>
    </junction>
    <junction id="31" type="priority" x="69.89" y="789.87" incLanes="-41_0 -41_1 -39_0 32_0 32_1 -37_0" intLanes=":31_0_0 :31_1_0 :31_1_1 :31_14_0 :31_4_0 :31_5_0 :31_6_0 :31_7_0 :31_8_0 :31_8_1 :31_15_0 :31_11_0 :31_12_0 :31_13_0" shape="67.53,804.66 79.82,801.08 78.75,796.87 78.13,793.13 77.95,789.86 78.23,787.07 78.95,784.74 80.12,782.89 75.27,778.71 73.60,780.01 72.82,780.11 72.08,779.86 71.37,779.24 70.70,778.26 59.54,784.53 60.80,787.25 61.51,789.95 61.67,792.63 61.29,795.30 60.35,797.95 58.87,800.58 64.19,804.14 65.55,802.72 66.14,802.61 66.66,802.89 67.13,803.58">
        <request index="0"  response="00000000000000" foes="00010000100000" cont="0"/>
        <request index="1"  response="00000000000000" foes="11110001100000" cont="0"/>
        <request index="2"  response="00000000000000" foes="11110001100000" cont="0"/>
        <request index="3"  response="00001110000000" foes="11001111100000" cont="1"/>
        <request index="4"  response="00001100000000" foes="00001100000000" cont="0"/>
        <request index="5"  response="00011100001111" foes="10011100001111" cont="0"/>
        <request index="6"  response="01011100001110" foes="01011100001110" cont="0"/>
        <request index="7"  response="00000000000000" foes="01000000001000" cont="0"/>
        <request index="8"  response="00000000000000" foes="11000001111000" cont="0"/>
        <request index="9"  response="00000000000000" foes="11000001111000" cont="0"/>
        <request index="10" response="00000000000111" foes="11000001100111" cont="1"/>
        <request index="11" response="00000000000110" foes="00000000000110" cont="0"/>
        <request index="12" response="00011110001110" foes="00011111001110" cont="0"/>
        <request index="13" response="00011100101110" foes="00011100101110" cont="0"/>
    </junction>
    <junction id="315" type="right_before_left" x="1102.48" y="616.10" incLanes="338_0 317_0 -340_0" intLanes=":315_0_0 :315_1_0 :315_2_0 :315_3_0 :315_4_0 :315_5_0" shape="1101.63,605.99 1095.75,608.51 1096.01,610.47 1095.54,611.09 1094.68,611.45 1093.42,611.58 1091.76,611.45 1090.92,617.80 1092.78,618.38 1093.13,618.84 1093.09,619.41 1092.65,620.10 1091.83,620.90 1095.96,625.79 1099.00,622.81 1101.21,619.69 1102.57,616.46 1103.10,613.09 1102.79,609.61">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="0"/>
    </junction>
    <junction id="318" type="priority" x="957.01" y="822.98" incLanes="-327_0 -324_0 -324_1 -322_0 319_0" intLanes=":318_0_0 :318_1_0 :318_2_0 :318_3_0 :318_4_0 :318_5_0 :318_6_0 :318_7_0 :318_8_0 :318_9_0 :318_10_0 :318_11_0" shape="957.24,834.99 963.38,833.16 963.49,831.03 964.20,830.27 965.35,829.73 966.94,829.39 968.96,829.26 968.83,816.47 966.85,816.11 966.36,815.65 966.22,814.99 966.42,814.15 966.95,813.11 961.53,809.72 959.51,812.32 958.70,812.85 958.01,812.86 957.45,812.35 957.02,811.33 950.87,813.08">
        <request index="0"  response="000000010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110010110000" foes="110010110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000000" foes="100110000111" cont="0"/>
        <request index="5"  response="000000000000" foes="011110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="7"  response="000000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000110011" foes="110000110011" cont="0"/>
        <request index="9"  response="000000100000" foes="000000100010" cont="0"/>
        <request index="10" response="000110100000" foes="000110100110" cont="0"/>
        <request index="11" response="000110011000" foes="000110011110" cont="0"/>
    </junction>
    <junction id="320" type="priority" x="1014.03" y="731.80" incLanes="-342_0 340_0 321_0 322_0" intLanes=":320_0_0 :320_1_0 :320_2_0 :320_3_0 :320_4_0 :320_5_0 :320_6_0 :320_7_0 :320_8_0 :320_9_0 :320_10_0 :320_11_0" shape="1012.17,745.43 1018.53,744.80 1018.06,740.96 1017.63,738.03 1017.42,735.60 1017.60,733.23 1018.33,730.50 1019.80,726.99 1013.99,724.29 1012.49,726.13 1011.45,726.61 1010.22,726.81 1008.79,726.72 1007.18,726.33 1005.29,732.45 1006.87,733.97 1006.93,735.29 1006.52,736.97 1005.61,739.02 1004.22,741.45 1009.65,744.84 1010.87,743.40 1011.34,743.29 1011.71,743.59 1011.99,744.31">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="110000000000" foes="110011110000" cont="0"/>
        <request index="3"  response="100000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="100000000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011000000110" foes="011110000110" cont="0"/>
        <request index="6"  response="010000000100" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111100" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110011" foes="110000110011" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000000000000" foes="000111100110" cont="0"/>
        <request index="11" response="000000000000" foes="000110011110" cont="0"/>
    </junction>
    <junction id="323" type="priority" x="1043.91" y="822.14" incLanes="342_0 324_0 324_1 -343_0" intLanes=":323_0_0 :323_1_0 :323_2_0 :323_3_0 :323_4_0 :323_5_0" shape="1039.82,809.09 1034.33,812.38 1035.03,814.29 1034.87,814.96 1034.38,815.45 1033.55,815.74 1032.39,815.85 1032.51,828.65 1035.67,829.04 1036.65,829.56 1037.24,830.29 1037.42,831.24 1037.21,832.40 1043.30,834.38 1044.34,830.17 1044.74,825.95 1044.48,821.74 1043.58,817.52 1042.02,813.31">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="101000" foes="101000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000000" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="0"/>
    </junction>
    <junction id="325" type="priority" x="1007.86" y="932.99" incLanes="-345_0 343_0 327_0 328_0" intLanes=":325_0_0 :325_1_0 :325_2_0 :325_3_0 :325_4_0 :325_12_0 :325_6_0 :325_7_0 :325_8_0 :325_9_0 :325_10_0 :325_13_0" shape="1008.09,955.73 1014.42,954.77 1013.26,948.18 1012.26,943.21 1011.64,939.07 1011.62,934.97 1012.40,930.15 1014.21,923.80 1008.13,921.82 1007.20,923.57 1006.65,923.84 1006.06,923.72 1005.41,923.19 1004.71,922.28 999.34,925.77 1002.34,931.10 1003.72,935.43 1003.85,939.35 1003.11,943.45 1001.85,948.30 1000.44,954.49 1006.73,955.70">
        <request index="0"  response="000000010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011110000" foes="110011110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000000" foes="100110000111" cont="0"/>
        <request index="5"  response="011000000000" foes="011110000110" cont="1"/>
        <request index="6"  response="010000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110011" foes="110000110011" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000000000000" foes="000111100110" cont="0"/>
        <request index="11" response="000000011000" foes="000110011110" cont="1"/>
    </junction>
    <junction id="329" type="priority" x="1043.70" y="1027.46" incLanes="345_0 331_0" intLanes=":329_0_0 :329_1_0" shape="1042.68,1019.99 1037.31,1023.46 1036.54,1029.82 1040.47,1030.00 1043.24,1029.45 1044.85,1028.18 1045.29,1026.18 1044.57,1023.45">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="33" type="priority" x="149.18" y="703.80" incLanes="-75_0 35_0 39_0" intLanes=":33_0_0 :33_1_0 :33_2_0 :33_6_0 :33_4_0 :33_5_0" shape="154.51,707.03 154.55,700.63 151.30,700.58 148.90,700.47 146.93,700.29 144.97,700.02 142.58,699.66 139.37,699.19 138.48,705.52 140.36,706.15 140.74,706.66 140.75,707.29 140.38,708.05 139.63,708.93 144.19,713.42 146.23,711.46 148.14,709.86 149.93,708.62 151.59,707.73 153.11,707.20">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="335" type="priority" x="1123.47" y="372.36" incLanes="-337_0" intLanes=":335_0_0" shape="1123.47,372.36 1121.01,370.31 1123.47,372.36">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="36" type="right_before_left" x="0.00" y="894.26" incLanes="-44_0 -46_0 37_0" intLanes=":36_0_0 :36_1_0 :36_2_0 :36_3_0 :36_4_0 :36_5_0" shape="1.91,903.61 7.39,900.31 6.89,898.33 7.30,897.57 8.16,896.97 9.45,896.52 11.19,896.22 10.47,889.86 8.51,889.74 8.05,889.37 7.93,888.78 8.15,887.99 8.72,886.98 3.40,883.42 1.36,886.97 0.04,890.44 -0.57,893.84 -0.46,897.17 0.37,900.43">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="0"/>
    </junction>
    <junction id="4" type="priority" x="180.78" y="11.70" incLanes="-53_0 -53_1 5_0" intLanes=":4_0_0 :4_1_0 :4_1_1" shape="177.23,17.17 182.03,5.30 179.91,4.88 178.45,5.47 177.32,6.72 176.17,8.28 174.68,9.81 172.49,10.94 174.40,17.05 175.44,16.78 175.83,16.75 176.21,16.81 176.66,16.94">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="40" type="priority" x="103.73" y="906.03" incLanes="-84_0 -84_1 41_0 41_1 46_0 48_0" intLanes=":40_0_0 :40_1_0 :40_14_0 :40_3_0 :40_4_0 :40_15_0 :40_6_0 :40_7_0 :40_7_1 :40_9_0 :40_10_0 :40_11_0 :40_11_1 :40_13_0" shape="108.11,916.69 115.25,906.06 112.38,903.99 110.43,902.19 109.11,900.38 108.18,898.30 107.35,895.67 106.37,892.22 94.08,895.80 94.29,897.79 93.98,898.35 93.40,898.62 92.55,898.61 91.43,898.31 89.31,904.35 92.47,905.72 94.92,907.37 96.66,909.29 97.68,911.47 97.98,913.93 97.57,916.66 103.76,918.32 104.70,916.42 105.36,915.98 106.15,915.87 107.07,916.11">
        <request index="0"  response="00000000010000" foes="00001000010000" cont="0"/>
        <request index="1"  response="00000000000000" foes="11111000110000" cont="0"/>
        <request index="2"  response="00001000010000" foes="11101110110000" cont="1"/>
        <request index="3"  response="00000000000000" foes="00000110000000" cont="0"/>
        <request index="4"  response="00000000000010" foes="10001110000111" cont="0"/>
        <request index="5"  response="00000000000110" foes="01111110000110" cont="1"/>
        <request index="6"  response="01100000000000" foes="01100000000000" cont="0"/>
        <request index="7"  response="00000000111100" foes="11100000111100" cont="0"/>
        <request index="8"  response="00000000111100" foes="11100000111100" cont="0"/>
        <request index="9"  response="01100000110011" foes="11100000110111" cont="0"/>
        <request index="10" response="00000000100010" foes="00000000100010" cont="0"/>
        <request index="11" response="00000110100110" foes="00001111100110" cont="0"/>
        <request index="12" response="00000110100110" foes="00001111100110" cont="0"/>
        <request index="13" response="00001110010110" foes="00001110010110" cont="0"/>
    </junction>
    <junction id="42" type="priority" x="56.35" y="996.92" incLanes="-51_0 -48_0 44_0" intLanes=":42_0_0 :42_6_0 :42_2_0 :42_3_0 :42_4_0 :42_5_0" shape="68.82,998.59 68.02,992.24 66.10,992.17 65.69,991.85 65.64,991.32 65.95,990.59 66.63,989.67 61.73,985.55 60.25,987.16 58.93,988.25 57.77,988.84 56.78,988.91 55.94,988.48 55.27,987.54 49.53,990.39 51.45,993.39 53.88,995.74 56.83,997.43 60.31,998.47 64.30,998.86">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="49" type="priority" x="183.97" y="987.99" incLanes="-88_0 -85_0 84_0 84_1 51_0" intLanes=":49_0_0 :49_1_0 :49_2_0 :49_3_0 :49_4_0 :49_5_0 :49_6_0 :49_7_0 :49_8_0 :49_9_0 :49_10_0 :49_11_0" shape="192.19,994.73 194.57,988.79 192.91,987.70 192.68,987.09 192.87,986.42 193.45,985.71 194.45,984.95 190.94,979.60 188.58,980.02 187.29,979.46 185.94,978.38 184.51,976.78 183.02,974.66 172.25,981.57 173.00,983.45 172.87,984.11 172.39,984.59 171.57,984.89 170.41,985.00 170.51,991.40 175.22,991.30 178.74,991.28 181.64,991.47 184.48,992.02 187.81,993.06">
        <request index="0"  response="000100000000" foes="000100010000" cont="0"/>
        <request index="1"  response="110100000000" foes="110100110000" cont="0"/>
        <request index="2"  response="110011000000" foes="110011110000" cont="0"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="010110000110" foes="010110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000000" foes="110000110011" cont="0"/>
        <request index="9"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="10" response="000111000000" foes="000111100110" cont="0"/>
        <request index="11" response="000110011000" foes="000110011110" cont="0"/>
    </junction>
    <junction id="52" type="priority" x="282.57" y="52.90" incLanes="-89_0 -91_0 -91_1 53_0 53_1" intLanes=":52_0_0 :52_0_1 :52_2_0 :52_3_0 :52_4_0 :52_4_1 :52_6_0 :52_6_1 :52_8_0" shape="285.98,63.58 291.27,59.97 290.35,57.84 290.37,56.88 290.71,56.00 291.37,55.20 292.36,54.48 285.75,43.51 283.26,44.60 282.02,44.83 280.78,44.85 279.54,44.66 278.30,44.27 273.50,56.13 276.48,57.21 278.82,57.94 280.73,58.63 282.42,59.58 284.10,61.13">
        <request index="0" response="000110000" foes="000110000" cont="0"/>
        <request index="1" response="000110000" foes="000110000" cont="0"/>
        <request index="2" response="111110000" foes="111110000" cont="0"/>
        <request index="3" response="000000000" foes="100000000" cont="0"/>
        <request index="4" response="000000000" foes="100000111" cont="0"/>
        <request index="5" response="000000000" foes="100000111" cont="0"/>
        <request index="6" response="000000000" foes="000000100" cont="0"/>
        <request index="7" response="000000000" foes="000000100" cont="0"/>
        <request index="8" response="000111000" foes="000111100" cont="0"/>
    </junction>
    <junction id="55" type="priority" x="332.13" y="125.50" incLanes="-94_0 -94_1 -92_0 89_0 56_0 56_1" intLanes=":55_0_0 :55_0_1 :55_14_0 :55_15_0 :55_4_0 :55_5_0 :55_6_0 :55_7_0 :55_8_0 :55_9_0 :55_10_0 :55_11_0 :55_12_0 :55_12_1" shape="337.18,133.72 340.89,121.46 338.90,120.37 338.33,119.58 338.04,118.62 338.03,117.51 338.30,116.23 332.18,114.36 331.24,116.05 330.64,116.25 329.95,116.02 329.19,115.36 328.34,114.27 323.05,117.88 323.89,119.87 323.81,120.70 323.39,121.43 322.64,122.05 321.55,122.56 325.96,134.58 328.25,133.73 330.02,133.13 331.53,132.81 333.05,132.78 334.84,133.08">
        <request index="0"  response="00000000000000" foes="00001000100000" cont="0"/>
        <request index="1"  response="00000000000000" foes="00001000100000" cont="0"/>
        <request index="2"  response="11110000000000" foes="11111001100000" cont="1"/>
        <request index="3"  response="11100000000000" foes="11100111100000" cont="1"/>
        <request index="4"  response="11000000000000" foes="11000000000000" cont="0"/>
        <request index="5"  response="11000100001111" foes="11001100001111" cont="0"/>
        <request index="6"  response="00110100001100" foes="00111100001100" cont="0"/>
        <request index="7"  response="00100000001000" foes="00100000001000" cont="0"/>
        <request index="8"  response="11100000001000" foes="11100001101000" cont="0"/>
        <request index="9"  response="11100001100111" foes="11100001100111" cont="0"/>
        <request index="10" response="00000000000000" foes="00000001000100" cont="0"/>
        <request index="11" response="00000000000000" foes="00001111001100" cont="0"/>
        <request index="12" response="00000000000000" foes="00001100111100" cont="0"/>
        <request index="13" response="00000000000000" foes="00001100111100" cont="0"/>
    </junction>
    <junction id="57" type="priority" x="289.09" y="250.58" incLanes="-97_0 58_0 58_1 60_0 60_1 62_0" intLanes=":57_0_0 :57_1_0 :57_1_1 :57_3_0 :57_4_0 :57_5_0 :57_6_0 :57_7_0 :57_8_0 :57_13_0 :57_10_0 :57_11_0 :57_12_0" shape="298.78,254.70 299.37,248.32 294.77,247.46 291.69,245.94 289.52,243.79 287.64,241.04 285.43,237.74 282.29,233.90 272.93,242.63 274.00,244.30 273.98,244.93 273.59,245.42 272.82,245.76 271.68,245.97 273.02,258.70 275.61,258.52 277.63,258.59 279.06,258.91 279.90,259.47 280.16,260.28 279.83,261.33 285.50,264.31 287.37,261.17 289.39,258.64 291.53,256.73 293.81,255.44 296.23,254.76">
        <request index="0"  response="0001000100000" foes="0001000100000" cont="0"/>
        <request index="1"  response="1111001100000" foes="1111001100000" cont="0"/>
        <request index="2"  response="1111001100000" foes="1111001100000" cont="0"/>
        <request index="3"  response="1100101100000" foes="1100101100000" cont="0"/>
        <request index="4"  response="0000000000000" foes="1000100000000" cont="0"/>
        <request index="5"  response="0000000000000" foes="1001100001111" cont="0"/>
        <request index="6"  response="0000000000000" foes="0101100001110" cont="0"/>
        <request index="7"  response="0000000000000" foes="0000000000000" cont="0"/>
        <request index="8"  response="0000001110000" foes="1100001111000" cont="0"/>
        <request index="9"  response="0000001100000" foes="1100001100111" cont="1"/>
        <request index="10" response="0000000000000" foes="0000000000110" cont="0"/>
        <request index="11" response="0001101000000" foes="0001101001110" cont="0"/>
        <request index="12" response="0001100110000" foes="0001100111110" cont="0"/>
    </junction>
    <junction id="6" type="priority" x="33.81" y="236.34" incLanes="-12_0 7_0" intLanes=":6_0_0 :6_1_0" shape="32.62,240.05 37.70,236.16 32.29,232.75 31.27,235.23 31.19,236.46 31.38,237.67 31.86,238.87">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="63" type="priority" x="318.24" y="377.71" incLanes="-101_0 -101_1 65_0 65_1 -99_0" intLanes=":63_0_0 :63_1_0 :63_1_1 :63_3_0 :63_3_1 :63_8_0 :63_6_0 :63_7_0" shape="323.33,383.87 322.70,371.08 319.80,371.17 317.65,371.09 315.88,370.86 314.12,370.50 312.00,370.00 309.15,369.40 306.67,381.96 308.59,382.74 309.03,383.34 309.11,384.08 308.85,384.95 308.24,385.96 313.40,389.74 314.81,388.02 316.32,386.60 317.93,385.48 319.63,384.65 321.43,384.11">
        <request index="0" response="00000000" foes="00100000" cont="0"/>
        <request index="1" response="00000000" foes="11100000" cont="0"/>
        <request index="2" response="00000000" foes="11100000" cont="0"/>
        <request index="3" response="00000000" foes="10000000" cont="0"/>
        <request index="4" response="00000000" foes="10000000" cont="0"/>
        <request index="5" response="00000111" foes="10000111" cont="1"/>
        <request index="6" response="00000110" foes="00000110" cont="0"/>
        <request index="7" response="00111110" foes="00111110" cont="0"/>
    </junction>
    <junction id="68" type="right_before_left" x="235.26" y="489.39" incLanes="99_0 69_0 70_0" intLanes=":68_0_0 :68_1_0 :68_2_0 :68_3_0 :68_4_0 :68_5_0" shape="241.12,486.94 236.01,483.09 233.76,484.91 232.16,485.60 230.24,486.13 228.00,486.51 225.43,486.74 225.80,493.13 227.81,493.40 228.33,493.85 228.52,494.50 228.39,495.37 227.93,496.45 233.59,499.43 235.02,496.67 236.08,494.62 236.98,492.95 237.97,491.33 239.27,489.44">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="0"/>
    </junction>
    <junction id="71" type="priority" x="322.19" y="600.23" incLanes="-108_0 -106_0 -106_1 -104_0 72_0" intLanes=":71_0_0 :71_1_0 :71_2_0 :71_3_0 :71_4_0 :71_12_0 :71_6_0 :71_7_0 :71_8_0 :71_9_0 :71_10_0 :71_13_0" shape="327.08,612.07 332.20,608.23 332.30,606.12 333.62,605.08 335.80,604.05 338.82,603.04 342.70,602.03 339.80,589.57 338.66,587.57 334.02,583.16 330.06,587.18 326.58,590.38 323.61,592.75 321.13,594.31 319.15,595.04 317.66,594.95 315.27,600.89 318.42,602.32 320.60,603.69 322.17,605.18 323.52,606.96 325.03,609.20">
        <request index="0"  response="000000010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110010110000" foes="110010110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000000" foes="100110000111" cont="0"/>
        <request index="5"  response="011000000000" foes="011110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="7"  response="110000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110011" foes="110000110011" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000000000000" foes="000110100110" cont="0"/>
        <request index="11" response="000000011000" foes="000110011110" cont="1"/>
    </junction>
    <junction id="73" type="right_before_left" x="230.81" y="708.24" incLanes="-109_0 -109_1 75_0 77_0 77_1" intLanes=":73_0_0 :73_1_0 :73_2_0 :73_3_0 :73_4_0 :73_5_0" shape="236.33,724.98 246.20,716.83 242.07,712.09 238.56,708.84 235.15,706.74 231.30,705.45 226.50,704.63 220.20,703.93 219.55,710.30 221.41,711.83 221.74,713.54 221.69,715.88 221.23,718.85 220.38,722.45 232.75,725.76 233.61,723.96 234.16,723.63 234.80,723.70 235.52,724.14">
        <request index="0" response="000000" foes="000000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="000000" cont="0"/>
        <request index="3" response="000010" foes="100010" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001000" foes="001010" cont="0"/>
    </junction>
    <junction id="76" type="priority" x="199.61" y="824.85" incLanes="-82_0 -82_1 -80_0 -77_0 -77_1" intLanes=":76_0_0 :76_0_1 :76_8_0 :76_3_0 :76_4_0 :76_5_0 :76_6_0 :76_6_1" shape="197.42,833.44 208.29,826.68 208.32,823.71 209.42,821.70 211.25,819.34 213.79,816.63 217.06,813.57 212.80,808.80 210.85,807.59 198.49,804.29 196.85,811.09 195.80,817.12 195.33,822.37 195.45,826.84 196.14,830.53">
        <request index="0" response="00000000" foes="00010000" cont="0"/>
        <request index="1" response="00000000" foes="00010000" cont="0"/>
        <request index="2" response="11100000" foes="11110000" cont="1"/>
        <request index="3" response="11000000" foes="11000000" cont="0"/>
        <request index="4" response="11000111" foes="11000111" cont="0"/>
        <request index="5" response="00000000" foes="00000100" cont="0"/>
        <request index="6" response="00000000" foes="00011100" cont="0"/>
        <request index="7" response="00000000" foes="00011100" cont="0"/>
    </junction>
    <junction id="78" type="priority" x="283.83" y="772.48" incLanes="-111_0 109_0 109_1 80_0" intLanes=":78_0_0 :78_1_0 :78_2_0 :78_3_0 :78_4_0 :78_5_0" shape="293.48,775.74 293.51,769.34 290.55,768.42 288.84,767.29 286.97,765.70 284.96,763.66 282.80,761.18 272.93,769.32 273.93,771.20 273.91,772.01 273.54,772.73 272.83,773.36 271.76,773.91 274.17,779.84 278.09,778.25 281.05,777.12 283.55,776.38 286.12,775.95 289.25,775.76">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="101000" foes="101000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000000" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="0"/>
    </junction>
    <junction id="8" type="priority" x="213.14" y="169.09" incLanes="-58_0 -58_1 -56_0 -56_1 10_0 -54_0 -54_1" intLanes=":8_0_0 :8_1_0 :8_2_0 :8_3_0 :8_4_0 :8_4_1 :8_6_0 :8_7_0 :8_8_0 :8_8_1 :8_10_0 :8_11_0 :8_12_0 :8_12_1 :8_15_0" shape="218.88,184.63 228.24,175.90 226.52,173.46 226.30,172.47 226.49,171.63 227.11,170.94 228.15,170.41 223.75,158.39 219.58,160.17 216.43,161.83 213.80,163.17 211.13,164.00 207.92,164.13 203.61,163.36 202.03,169.56 203.89,171.39 204.21,173.18 204.13,175.54 203.64,178.47 202.74,181.99 215.04,185.55 215.96,183.74 216.55,183.40 217.24,183.43 218.01,183.84">
        <request index="0"  response="000000000110000" foes="000000000110000" cont="0"/>
        <request index="1"  response="111100001110000" foes="111110001110000" cont="0"/>
        <request index="2"  response="111001101110000" foes="111001101110000" cont="0"/>
        <request index="3"  response="000000000000000" foes="000001100000000" cont="0"/>
        <request index="4"  response="000000000000000" foes="100011100000111" cont="0"/>
        <request index="5"  response="000000000000000" foes="100011100000111" cont="0"/>
        <request index="6"  response="011100000000000" foes="011111100000110" cont="0"/>
        <request index="7"  response="011000000000000" foes="011000000000000" cont="0"/>
        <request index="8"  response="111000001111000" foes="111000001111100" cont="0"/>
        <request index="9"  response="111000001111000" foes="111000001111100" cont="0"/>
        <request index="10" response="111000001110010" foes="111000001110010" cont="0"/>
        <request index="11" response="000000000000000" foes="000000001000010" cont="0"/>
        <request index="12" response="000000000000000" foes="000011111000110" cont="0"/>
        <request index="13" response="000000000000000" foes="000011111000110" cont="0"/>
        <request index="14" response="000000000110000" foes="000011100110110" cont="1"/>
    </junction>
    <junction id="81" type="priority" x="267.21" y="933.48" incLanes="-112_0 -114_0 82_0 82_1 85_0" intLanes=":81_0_0 :81_1_0 :81_12_0 :81_3_0 :81_4_0 :81_5_0 :81_6_0 :81_7_0 :81_13_0 :81_9_0 :81_10_0 :81_11_0" shape="269.94,943.91 275.37,940.52 274.64,938.67 274.78,938.05 275.26,937.63 276.08,937.42 277.24,937.42 277.71,931.03 274.64,930.11 273.16,929.13 271.71,927.80 270.30,926.13 268.92,924.11 258.05,930.87 258.85,933.00 258.80,933.97 258.44,934.87 257.78,935.70 256.82,936.46 260.32,941.81 262.23,940.80 264.01,940.33 265.68,940.41 267.22,941.03 268.64,942.19">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="110100110000" cont="0"/>
        <request index="2"  response="000011000000" foes="110011110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="110110000110" foes="110110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000011" foes="110000110011" cont="1"/>
        <request index="9"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110011110" foes="000110111110" cont="0"/>
    </junction>
    <junction id="86" type="priority" x="320.92" y="1019.63" incLanes="-117_0 -115_0 -115_1 112_0 88_0" intLanes=":86_0_0 :86_1_0 :86_2_0 :86_3_0 :86_4_0 :86_5_0 :86_6_0 :86_7_0 :86_8_0 :86_9_0 :86_10_0 :86_11_0" shape="330.89,1025.86 332.68,1019.72 330.89,1018.48 330.58,1017.49 330.65,1016.25 331.12,1014.77 331.96,1013.03 320.80,1006.77 319.48,1008.33 318.81,1008.53 318.12,1008.36 317.43,1007.80 316.73,1006.86 311.30,1010.24 312.28,1011.99 312.84,1013.40 312.98,1014.47 312.70,1015.21 312.00,1015.62 310.88,1015.69 310.42,1022.07 314.85,1022.41 318.12,1022.75 320.80,1023.16 323.45,1023.76 326.62,1024.63">
        <request index="0"  response="000000010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110010110000" foes="110010110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000000" foes="100110000111" cont="0"/>
        <request index="5"  response="000000000000" foes="011110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="7"  response="000000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000110011" foes="110000110011" cont="0"/>
        <request index="9"  response="000000100000" foes="000000100010" cont="0"/>
        <request index="10" response="000110100000" foes="000110100110" cont="0"/>
        <request index="11" response="000110011000" foes="000110011110" cont="0"/>
    </junction>
    <junction id="90" type="priority" x="370.41" y="0.00" incLanes="-120_0 91_0 91_1 92_0" intLanes=":90_0_0 :90_1_0 :90_2_0 :90_6_0 :90_4_0 :90_5_0" shape="376.64,4.09 377.51,-2.25 372.25,-2.90 368.22,-3.11 364.89,-2.77 361.69,-1.76 358.07,0.04 353.49,2.72 360.09,13.68 361.87,12.96 362.37,13.09 362.62,13.55 362.61,14.33 362.35,15.45 368.47,17.31 369.87,13.12 371.25,9.72 372.62,7.12 373.97,5.32 375.31,4.31">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="101000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000000" foes="000000" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="93" type="priority" x="444.88" y="159.64" incLanes="-126_0 -123_0 94_0 94_1 -121_0" intLanes=":93_0_0 :93_1_0 :93_2_0 :93_3_0 :93_4_0 :93_5_0 :93_6_0 :93_12_0 :93_13_0 :93_9_0 :93_10_0 :93_11_0" shape="447.05,169.37 452.52,166.04 451.78,163.45 452.18,162.38 453.10,161.46 454.52,160.69 456.46,160.07 454.93,153.86 451.43,154.52 448.80,154.55 446.61,154.09 444.43,153.26 441.83,152.18 438.38,150.98 434.67,163.23 436.57,164.26 437.04,164.97 437.19,165.81 437.01,166.78 436.52,167.87 442.08,171.03 443.92,168.59 444.77,168.08 445.57,168.03 446.33,168.47">
        <request index="0"  response="000100010000" foes="000100010000" cont="0"/>
        <request index="1"  response="110100110000" foes="110100110000" cont="0"/>
        <request index="2"  response="110011110000" foes="110011110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000000" foes="100110000111" cont="0"/>
        <request index="5"  response="000000000000" foes="010110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000111000" foes="110000111100" cont="1"/>
        <request index="8"  response="000000110000" foes="110000110011" cont="1"/>
        <request index="9"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="10" response="000111100000" foes="000111100110" cont="0"/>
        <request index="11" response="000110011000" foes="000110011110" cont="0"/>
    </junction>
    <junction id="95" type="priority" x="399.58" y="239.26" incLanes="-129_0 121_0 97_0 -128_0 -128_1" intLanes=":95_0_0 :95_1_0 :95_2_0 :95_3_0 :95_4_0 :95_12_0 :95_6_0 :95_7_0 :95_8_0 :95_9_0 :95_10_0 :95_13_0" shape="410.02,241.46 409.40,235.09 407.40,234.92 406.90,234.51 406.74,233.89 406.90,233.05 407.39,232.00 401.83,228.84 399.80,232.19 398.00,234.55 396.14,236.21 393.93,237.43 391.09,238.49 387.32,239.67 389.19,245.79 391.30,245.58 392.03,245.91 392.54,246.52 392.83,247.42 392.90,248.61 405.69,249.00 405.87,246.80 406.27,244.99 406.88,243.54 407.71,242.47 408.75,241.78">
        <request index="0"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="1"  response="111000110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011110000" foes="110011110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000000" foes="100110000110" cont="0"/>
        <request index="5"  response="011000000000" foes="011110000110" cont="1"/>
        <request index="6"  response="010000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110010" foes="110000110010" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000000000000" foes="000111100110" cont="0"/>
        <request index="11" response="000000011000" foes="000110011110" cont="1"/>
    </junction>

    <junction id=":107_12_0" type="internal" x="389.13" y="691.18" incLanes=":107_2_0 136_0" intLanes=":107_4_0 :107_5_0 :107_6_0 :107_7_0 :107_10_0 :107_11_0"/>
    <junction id=":107_13_0" type="internal" x="390.26" y="680.63" incLanes=":107_8_0 -141_0" intLanes=":107_0_0 :107_1_0 :107_4_0 :107_5_0 :107_10_0 :107_11_0"/>
    <junction id=":110_12_0" type="internal" x="423.91" y="760.82" incLanes=":110_5_0 111_0" intLanes=":110_1_0 :110_2_0 :110_7_0 :110_8_0 :110_9_0 :110_10_0"/>
    <junction id=":124_12_0" type="internal" x="510.56" y="225.45" incLanes=":124_5_0 129_0" intLanes=":124_1_0 :124_2_0 :124_7_0 :124_8_0 :124_9_0 :124_10_0"/>
    <junction id=":131_12_0" type="internal" x="473.08" y="466.18" incLanes=":131_2_0 133_0" intLanes=":131_4_0 :131_5_0 :131_6_0 :131_7_0 :131_10_0 :131_11_0"/>
    <junction id=":131_13_0" type="internal" x="470.28" y="457.94" incLanes=":131_8_0 -170_0" intLanes=":131_0_0 :131_1_0 :131_4_0 :131_5_0 :131_10_0 :131_11_0"/>
    <junction id=":145_13_0" type="internal" x="509.50" y="806.53" incLanes=":145_2_0 -179_0 -179_1" intLanes=":145_4_0 :145_5_0 :145_6_0 :145_7_0 :145_7_1 :145_11_0 :145_12_0"/>
    <junction id=":145_14_0" type="internal" x="514.62" y="795.23" incLanes=":145_9_0 -184_0 -184_1" intLanes=":145_0_0 :145_1_0 :145_4_0 :145_5_0 :145_11_0 :145_12_0"/>
    <junction id=":16_15_0" type="internal" x="181.38" y="269.67" incLanes=":16_13_0 54_0 54_1" intLanes=":16_1_0 :16_2_0 :16_6_0 :16_7_0 :16_8_0 :16_9_0 :16_9_1"/>
    <junction id=":16_16_0" type="internal" x="179.86" y="273.08" incLanes=":16_14_0 54_0 54_1" intLanes=":16_1_0 :16_2_0 :16_3_0 :16_4_0 :16_4_1 :16_8_0 :16_9_0 :16_9_1"/>
    <junction id=":173_12_0" type="internal" x="632.69" y="566.56" incLanes=":173_1_0 175_0" intLanes=":173_4_0 :173_5_0 :173_8_0 :173_9_0 :173_10_0 :173_11_0"/>
    <junction id=":173_13_0" type="internal" x="632.90" y="566.61" incLanes=":173_2_0 175_0" intLanes=":173_4_0 :173_5_0 :173_6_0 :173_7_0 :173_10_0 :173_11_0"/>
    <junction id=":188_12_0" type="internal" x="642.49" y="1030.61" incLanes=":188_1_0 190_0" intLanes=":188_4_0 :188_5_0 :188_8_0 :188_9_0 :188_10_0 :188_11_0"/>
    <junction id=":188_13_0" type="internal" x="643.16" y="1030.59" incLanes=":188_2_0 190_0" intLanes=":188_4_0 :188_5_0 :188_6_0 :188_7_0 :188_10_0 :188_11_0"/>
    <junction id=":19_12_0" type="internal" x="216.57" y="346.66" incLanes=":19_1_0 21_0" intLanes=":19_4_0 :19_5_0 :19_8_0 :19_9_0 :19_10_0 :19_11_0"/>
    <junction id=":19_13_0" type="internal" x="217.82" y="347.10" incLanes=":19_2_0 21_0" intLanes=":19_4_0 :19_5_0 :19_6_0 :19_7_0 :19_10_0 :19_11_0"/>
    <junction id=":191_12_0" type="internal" x="716.18" y="64.36" incLanes=":191_7_0 -227_0" intLanes=":191_2_0 :191_3_0 :191_4_0 :191_5_0 :191_10_0 :191_11_0"/>
    <junction id=":191_13_0" type="internal" x="715.65" y="64.27" incLanes=":191_8_0 -227_0" intLanes=":191_0_0 :191_1_0 :191_4_0 :191_5_0 :191_10_0 :191_11_0"/>
    <junction id=":193_12_0" type="internal" x="687.60" y="162.02" incLanes=":193_5_0 -199_0" intLanes=":193_1_0 :193_2_0 :193_7_0 :193_8_0 :193_9_0 :193_10_0"/>
    <junction id=":196_12_0" type="internal" x="785.86" y="147.77" incLanes=":196_1_0 197_0" intLanes=":196_4_0 :196_5_0 :196_8_0 :196_9_0 :196_10_0 :196_11_0"/>
    <junction id=":196_13_0" type="internal" x="786.19" y="147.64" incLanes=":196_2_0 197_0" intLanes=":196_4_0 :196_5_0 :196_6_0 :196_7_0 :196_10_0 :196_11_0"/>
    <junction id=":198_12_0" type="internal" x="704.28" y="250.29" incLanes=":198_4_0 -231_0" intLanes=":198_0_0 :198_1_0 :198_2_0 :198_7_0 :198_8_0 :198_11_0"/>
    <junction id=":198_13_0" type="internal" x="704.50" y="250.94" incLanes=":198_5_0 -231_0" intLanes=":198_1_0 :198_2_0 :198_7_0 :198_8_0 :198_9_0 :198_10_0"/>
    <junction id=":2_6_0" type="internal" x="78.10" y="163.77" incLanes=":2_5_0 3_0" intLanes=":2_1_0 :2_2_0 :2_3_0"/>
    <junction id=":204_12_0" type="internal" x="738.31" y="352.92" incLanes=":204_1_0 -232_0" intLanes=":204_4_0 :204_5_0 :204_8_0 :204_9_0 :204_10_0 :204_11_0"/>
    <junction id=":204_13_0" type="internal" x="738.89" y="352.24" incLanes=":204_2_0 -232_0" intLanes=":204_4_0 :204_5_0 :204_6_0 :204_7_0 :204_10_0 :204_11_0"/>
    <junction id=":207_12_0" type="internal" x="688.64" y="468.04" incLanes=":207_5_0 211_0" intLanes=":207_1_0 :207_2_0 :207_7_0 :207_8_0 :207_9_0 :207_10_0"/>
    <junction id=":207_13_0" type="internal" x="683.99" y="474.01" incLanes=":207_11_0 232_0" intLanes=":207_1_0 :207_2_0 :207_3_0 :207_4_0 :207_7_0 :207_8_0"/>
    <junction id=":212_14_0" type="internal" x="737.64" y="606.70" incLanes=":212_13_0 213_0 213_1" intLanes=":212_1_0 :212_1_1 :212_3_0 :212_4_0 :212_5_0 :212_5_1 :212_9_0 :212_10_0"/>
    <junction id=":216_12_0" type="internal" x="725.09" y="725.06" incLanes=":216_2_0 240_0" intLanes=":216_4_0 :216_5_0 :216_6_0 :216_7_0 :216_10_0 :216_11_0"/>
    <junction id=":216_13_0" type="internal" x="725.42" y="719.51" incLanes=":216_8_0 -245_0" intLanes=":216_0_0 :216_1_0 :216_4_0 :216_5_0 :216_10_0 :216_11_0"/>
    <junction id=":219_12_0" type="internal" x="690.05" y="953.99" incLanes=":219_11_0 -258_0" intLanes=":219_1_0 :219_2_0 :219_3_0 :219_4_0 :219_7_0 :219_8_0"/>
    <junction id=":22_12_0" type="internal" x="128.90" y="497.33" incLanes=":22_2_0 24_0" intLanes=":22_4_0 :22_5_0 :22_6_0 :22_7_0 :22_10_0 :22_11_0"/>
    <junction id=":22_13_0" type="internal" x="125.43" y="493.99" incLanes=":22_8_0 -67_0" intLanes=":22_0_0 :22_1_0 :22_4_0 :22_5_0 :22_10_0 :22_11_0"/>
    <junction id=":223_6_0" type="internal" x="751.02" y="1037.52" incLanes=":223_1_0 224_0" intLanes=":223_3_0 :223_4_0 :223_5_0"/>
    <junction id=":233_6_0" type="internal" x="814.47" y="287.95" incLanes=":233_5_0 -270_0" intLanes=":233_1_0 :233_2_0 :233_3_0"/>
    <junction id=":242_12_0" type="internal" x="893.95" y="596.48" incLanes=":242_2_0 -278_0" intLanes=":242_4_0 :242_5_0 :242_6_0 :242_7_0 :242_10_0 :242_11_0"/>
    <junction id=":242_13_0" type="internal" x="894.44" y="589.62" incLanes=":242_8_0 -282_0" intLanes=":242_0_0 :242_1_0 :242_4_0 :242_5_0 :242_10_0 :242_11_0"/>
    <junction id=":246_12_0" type="internal" x="784.19" y="728.45" incLanes=":246_7_0 -284_0" intLanes=":246_2_0 :246_3_0 :246_4_0 :246_5_0 :246_10_0 :246_11_0"/>
    <junction id=":246_13_0" type="internal" x="783.73" y="728.43" incLanes=":246_8_0 -284_0" intLanes=":246_0_0 :246_1_0 :246_4_0 :246_5_0 :246_10_0 :246_11_0"/>
    <junction id=":25_6_0" type="internal" x="114.96" y="575.66" incLanes=":25_1_0 -27_0" intLanes=":25_3_0 :25_4_0 :25_5_0"/>
    <junction id=":254_14_0" type="internal" x="780.65" y="920.94" incLanes=":254_2_0 258_0 258_1" intLanes=":254_5_0 :254_6_0 :254_9_0 :254_10_0 :254_11_0 :254_12_0 :254_12_1"/>
    <junction id=":254_15_0" type="internal" x="781.01" y="920.97" incLanes=":254_3_0 258_0 258_1" intLanes=":254_5_0 :254_6_0 :254_7_0 :254_8_0 :254_11_0 :254_12_0 :254_12_1"/>
    <junction id=":279_12_0" type="internal" x="992.40" y="595.19" incLanes=":279_2_0 313_0" intLanes=":279_4_0 :279_5_0 :279_6_0 :279_7_0 :279_10_0 :279_11_0"/>
    <junction id=":279_13_0" type="internal" x="985.56" y="587.83" incLanes=":279_8_0 -317_0" intLanes=":279_0_0 :279_1_0 :279_4_0 :279_5_0 :279_10_0 :279_11_0"/>
    <junction id=":281_12_0" type="internal" x="917.17" y="703.72" incLanes=":281_11_0 282_0" intLanes=":281_1_0 :281_2_0 :281_3_0 :281_4_0 :281_7_0 :281_8_0"/>
    <junction id=":29_12_0" type="internal" x="208.58" y="555.73" incLanes=":29_2_0 30_0 30_1" intLanes=":29_4_0 :29_5_0 :29_6_0 :29_7_0 :29_10_0 :29_11_0"/>
    <junction id=":293_12_0" type="internal" x="993.22" y="172.80" incLanes=":293_8_0 -301_0" intLanes=":293_0_0 :293_1_0 :293_4_0 :293_5_0 :293_10_0 :293_11_0"/>
    <junction id=":302_12_0" type="internal" x="1015.02" y="255.10" incLanes=":302_1_0 308_0" intLanes=":302_4_0 :302_5_0 :302_8_0 :302_9_0 :302_10_0 :302_11_0"/>
    <junction id=":302_13_0" type="internal" x="1017.45" y="252.35" incLanes=":302_2_0 308_0" intLanes=":302_4_0 :302_5_0 :302_6_0 :302_7_0 :302_10_0 :302_11_0"/>
    <junction id=":309_12_0" type="internal" x="1055.25" y="508.79" incLanes=":309_2_0 311_0" intLanes=":309_4_0 :309_5_0 :309_6_0 :309_7_0 :309_10_0 :309_11_0"/>
    <junction id=":309_13_0" type="internal" x="1051.52" y="500.27" incLanes=":309_8_0 -338_0" intLanes=":309_0_0 :309_1_0 :309_4_0 :309_5_0 :309_10_0 :309_11_0"/>
    <junction id=":31_14_0" type="internal" x="70.90" y="796.66" incLanes=":31_3_0 32_0 32_1" intLanes=":31_5_0 :31_6_0 :31_7_0 :31_8_0 :31_8_1 :31_12_0 :31_13_0"/>
    <junction id=":31_15_0" type="internal" x="68.12" y="785.14" incLanes=":31_10_0 -41_0 -41_1" intLanes=":31_0_0 :31_1_0 :31_1_1 :31_5_0 :31_6_0 :31_12_0 :31_13_0"/>
    <junction id=":325_12_0" type="internal" x="1010.96" y="927.02" incLanes=":325_5_0 328_0" intLanes=":325_1_0 :325_2_0 :325_7_0 :325_8_0 :325_9_0 :325_10_0"/>
    <junction id=":325_13_0" type="internal" x="1003.18" y="952.91" incLanes=":325_11_0 343_0" intLanes=":325_1_0 :325_2_0 :325_3_0 :325_4_0 :325_7_0 :325_8_0"/>
    <junction id=":33_6_0" type="internal" x="144.20" y="702.14" incLanes=":33_3_0 -75_0" intLanes=":33_0_0 :33_1_0 :33_5_0"/>
    <junction id=":40_14_0" type="internal" x="105.56" y="908.57" incLanes=":40_2_0 41_1" intLanes=":40_4_0 :40_5_0 :40_6_0 :40_7_0 :40_7_1 :40_11_0 :40_11_1 :40_13_0"/>
    <junction id=":40_15_0" type="internal" x="102.41" y="898.02" incLanes=":40_5_0 -84_0 -84_1" intLanes=":40_1_0 :40_2_0 :40_7_0 :40_7_1 :40_9_0 :40_10_0 :40_11_0 :40_11_1"/>
    <junction id=":42_6_0" type="internal" x="60.24" y="996.01" incLanes=":42_1_0 44_0" intLanes=":42_3_0 :42_4_0 :42_5_0"/>
    <junction id=":55_14_0" type="internal" x="334.51" y="127.34" incLanes=":55_2_0 56_0 56_1" intLanes=":55_5_0 :55_6_0 :55_9_0 :55_10_0 :55_11_0 :55_12_0 :55_12_1"/>
    <junction id=":55_15_0" type="internal" x="335.85" y="127.67" incLanes=":55_3_0 56_0 56_1" intLanes=":55_5_0 :55_6_0 :55_7_0 :55_8_0 :55_11_0 :55_12_0 :55_12_1"/>
    <junction id=":57_13_0" type="internal" x="274.29" y="250.75" incLanes=":57_9_0 58_0 58_1" intLanes=":57_0_0 :57_1_0 :57_1_1 :57_5_0 :57_6_0 :57_11_0 :57_12_0"/>
    <junction id=":63_8_0" type="internal" x="312.88" y="375.83" incLanes=":63_5_0 -101_0 -101_1" intLanes=":63_0_0 :63_1_0 :63_1_1 :63_7_0"/>
    <junction id=":71_12_0" type="internal" x="339.12" y="597.14" incLanes=":71_5_0 72_0" intLanes=":71_1_0 :71_2_0 :71_7_0 :71_8_0 :71_9_0 :71_10_0"/>
    <junction id=":71_13_0" type="internal" x="319.29" y="597.78" incLanes=":71_11_0 -106_0" intLanes=":71_1_0 :71_2_0 :71_3_0 :71_4_0 :71_7_0 :71_8_0"/>
    <junction id=":76_8_0" type="internal" x="200.83" y="827.10" incLanes=":76_2_0 -77_0 -77_1" intLanes=":76_4_0 :76_5_0 :76_6_0 :76_6_1"/>
    <junction id=":8_15_0" type="internal" x="211.07" y="175.98" incLanes=":8_14_0 -56_0 -56_1" intLanes=":8_1_0 :8_2_0 :8_3_0 :8_4_0 :8_4_1 :8_8_0 :8_8_1 :8_10_0"/>
    <junction id=":81_12_0" type="internal" x="269.23" y="935.81" incLanes=":81_2_0 82_0" intLanes=":81_4_0 :81_5_0 :81_6_0 :81_7_0 :81_10_0 :81_11_0"/>
    <junction id=":81_13_0" type="internal" x="266.14" y="930.07" incLanes=":81_8_0 -112_0" intLanes=":81_0_0 :81_1_0 :81_4_0 :81_5_0 :81_10_0 :81_11_0"/>
    <junction id=":90_6_0" type="internal" x="358.73" y="6.09" incLanes=":90_3_0 -120_0" intLanes=":90_0_0 :90_1_0 :90_5_0"/>
    <junction id=":93_12_0" type="internal" x="440.56" y="157.05" incLanes=":93_7_0 -123_0" intLanes=":93_2_0 :93_3_0 :93_4_0 :93_5_0 :93_10_0 :93_11_0"/>
    <junction id=":93_13_0" type="internal" x="439.45" y="156.83" incLanes=":93_8_0 -123_0" intLanes=":93_0_0 :93_1_0 :93_4_0 :93_5_0 :93_10_0 :93_11_0"/>
    <junction id=":95_12_0" type="internal" x="402.19" y="235.50" incLanes=":95_5_0 -128_0" intLanes=":95_1_0 :95_2_0 :95_7_0 :95_8_0 :95_9_0 :95_10_0"/>
    <junction id=":95_13_0" type="internal" x="398.83" y="243.46" incLanes=":95_11_0 121_0" intLanes=":95_1_0 :95_2_0 :95_3_0 :95_4_0 :95_7_0 :95_8_0"/>

    <connection from="-10" to="7" fromLane="0" toLane="0" via=":2_0_0" dir="r" state="m"/>
    <connection from="-10" to="-3" fromLane="0" toLane="0" via=":2_1_0" dir="l" state="m"/>
    <connection from="-101" to="99" fromLane="0" toLane="0" via=":63_0_0" dir="r" state="M"/>
    <connection from="-101" to="-65" fromLane="0" toLane="0" via=":63_1_0" dir="s" state="M"/>
    <connection from="-101" to="-65" fromLane="1" toLane="1" via=":63_1_1" dir="s" state="M"/>
    <connection from="-104" to="106" fromLane="0" toLane="0" via=":71_6_0" dir="r" state="M"/>
    <connection from="-104" to="108" fromLane="0" toLane="0" via=":71_7_0" dir="R" state="m"/>
    <connection from="-104" to="-72" fromLane="0" toLane="0" via=":71_8_0" dir="l" state="m"/>
    <connection from="-106" to="108" fromLane="0" toLane="0" via=":71_3_0" dir="r" state="M"/>
    <connection from="-106" to="-72" fromLane="0" toLane="0" via=":71_4_0" dir="s" state="M"/>
    <connection from="-106" to="104" fromLane="1" toLane="0" via=":71_5_0" dir="l" state="m"/>
    <connection from="-108" to="-72" fromLane="0" toLane="0" via=":71_0_0" dir="s" state="m"/>
    <connection from="-108" to="104" fromLane="0" toLane="0" via=":71_1_0" dir="L" state="m"/>
    <connection from="-108" to="106" fromLane="0" toLane="1" via=":71_2_0" dir="l" state="m"/>
    <connection from="-109" to="-77" fromLane="0" toLane="0" via=":73_0_0" dir="r" state="M"/>
    <connection from="-109" to="-75" fromLane="1" toLane="0" via=":73_1_0" dir="R" state="="/>
    <connection from="-111" to="-80" fromLane="0" toLane="0" via=":78_0_0" dir="s" state="m"/>
    <connection from="-111" to="-109" fromLane="0" toLane="1" via=":78_1_0" dir="l" state="m"/>
    <connection from="-112" to="-85" fromLane="0" toLane="0" via=":81_0_0" dir="r" state="M"/>
    <connection from="-112" to="-82" fromLane="0" toLane="1" via=":81_1_0" dir="s" state="M"/>
    <connection from="-112" to="114" fromLane="0" toLane="0" via=":81_2_0" dir="l" state="m"/>
    <connection from="-114" to="112" fromLane="0" toLane="0" via=":81_3_0" dir="r" state="m"/>
    <connection from="-114" to="-85" fromLane="0" toLane="0" via=":81_4_0" dir="s" state="m"/>
    <connection from="-114" to="-82" fromLane="0" toLane="1" via=":81_5_0" dir="l" state="m"/>
    <connection from="-115" to="117" fromLane="0" toLane="0" via=":86_3_0" dir="r" state="M"/>
    <connection from="-115" to="-88" fromLane="0" toLane="0" via=":86_4_0" dir="L" state="M"/>
    <connection from="-115" to="-112" fromLane="1" toLane="0" via=":86_5_0" dir="l" state="M"/>
    <connection from="-117" to="-88" fromLane="0" toLane="0" via=":86_0_0" dir="s" state="m"/>
    <connection from="-117" to="-112" fromLane="0" toLane="0" via=":86_1_0" dir="L" state="m"/>
    <connection from="-117" to="115" fromLane="0" toLane="1" via=":86_2_0" dir="l" state="m"/>
    <connection from="-12" to="-7" fromLane="0" toLane="0" via=":6_0_0" dir="l" state="M"/>
    <connection from="-120" to="-92" fromLane="0" toLane="0" via=":90_0_0" dir="r" state="M"/>
    <connection from="-120" to="-91" fromLane="0" toLane="1" via=":90_1_0" dir="s" state="M"/>
    <connection from="-121" to="-94" fromLane="0" toLane="0" via=":93_9_0" dir="r" state="M"/>
    <connection from="-121" to="123" fromLane="0" toLane="0" via=":93_10_0" dir="L" state="m"/>
    <connection from="-121" to="126" fromLane="0" toLane="0" via=":93_11_0" dir="l" state="m"/>
    <connection from="-123" to="126" fromLane="0" toLane="0" via=":93_3_0" dir="r" state="M"/>
    <connection from="-123" to="121" fromLane="0" toLane="0" via=":93_4_0" dir="R" state="M"/>
    <connection from="-123" to="-94" fromLane="0" toLane="1" via=":93_5_0" dir="s" state="M"/>
    <connection from="-126" to="121" fromLane="0" toLane="0" via=":93_0_0" dir="r" state="m"/>
    <connection from="-126" to="-94" fromLane="0" toLane="1" via=":93_1_0" dir="s" state="m"/>
    <connection from="-126" to="123" fromLane="0" toLane="0" via=":93_2_0" dir="l" state="m"/>
    <connection from="-128" to="-97" fromLane="0" toLane="0" via=":95_9_0" dir="r" state="M"/>
    <connection from="-128" to="-121" fromLane="0" toLane="0" via=":95_10_0" dir="s" state="M"/>
    <connection from="-128" to="129" fromLane="1" toLane="0" via=":95_11_0" dir="l" state="m"/>
    <connection from="-129" to="128" fromLane="0" toLane="0" via=":95_0_0" dir="r" state="M"/>
    <connection from="-129" to="-97" fromLane="0" toLane="0" via=":95_1_0" dir="s" state="m"/>
    <connection from="-129" to="-121" fromLane="0" toLane="0" via=":95_2_0" dir="l" state="m"/>
    <connection from="-130" to="-101" fromLane="0" toLane="0" via=":100_12_0" dir="r" state="M"/>
    <connection from="-130" to="-128" fromLane="0" toLane="0" via=":100_13_0" dir="s" state="="/>
    <connection from="-130" to="-128" fromLane="1" toLane="1" via=":100_13_1" dir="s" state="="/>
    <connection from="-130" to="133" fromLane="1" toLane="1" via=":100_15_0" dir="l" state="="/>
    <connection from="-133" to="130" fromLane="0" toLane="0" via=":100_0_0" dir="r" state="M"/>
    <connection from="-133" to="-101" fromLane="0" toLane="1" via=":100_1_0" dir="R" state="="/>
    <connection from="-133" to="-128" fromLane="0" toLane="0" via=":100_2_0" dir="s" state="="/>
    <connection from="-133" to="-128" fromLane="1" toLane="1" via=":100_2_1" dir="s" state="="/>
    <connection from="-134" to="-104" fromLane="0" toLane="0" via=":102_0_0" dir="r" state="m"/>
    <connection from="-134" to="-130" fromLane="0" toLane="1" via=":102_1_0" dir="s" state="m"/>
    <connection from="-134" to="135" fromLane="0" toLane="0" via=":102_2_0" dir="l" state="m"/>
    <connection from="-135" to="134" fromLane="0" toLane="0" via=":102_3_0" dir="r" state="m"/>
    <connection from="-135" to="-104" fromLane="0" toLane="0" via=":102_4_0" dir="s" state="m"/>
    <connection from="-135" to="-130" fromLane="0" toLane="1" via=":102_5_0" dir="l" state="m"/>
    <connection from="-136" to="-106" fromLane="0" toLane="0" via=":105_9_0" dir="r" state="M"/>
    <connection from="-136" to="-134" fromLane="0" toLane="0" via=":105_10_0" dir="s" state="m"/>
    <connection from="-136" to="139" fromLane="0" toLane="0" via=":105_11_0" dir="l" state="m"/>
    <connection from="-139" to="136" fromLane="0" toLane="0" via=":105_0_0" dir="r" state="m"/>
    <connection from="-139" to="-106" fromLane="0" toLane="1" via=":105_1_0" dir="R" state="m"/>
    <connection from="-139" to="-134" fromLane="0" toLane="0" via=":105_2_0" dir="s" state="m"/>
    <connection from="-141" to="-108" fromLane="0" toLane="0" via=":107_0_0" dir="s" state="M"/>
    <connection from="-141" to="-136" fromLane="0" toLane="0" via=":107_1_0" dir="L" state="M"/>
    <connection from="-141" to="142" fromLane="0" toLane="0" via=":107_2_0" dir="l" state="m"/>
    <connection from="-142" to="141" fromLane="0" toLane="0" via=":107_3_0" dir="r" state="m"/>
    <connection from="-142" to="-108" fromLane="0" toLane="0" via=":107_4_0" dir="L" state="m"/>
    <connection from="-142" to="-136" fromLane="0" toLane="0" via=":107_5_0" dir="l" state="m"/>
    <connection from="-144" to="146" fromLane="0" toLane="0" via=":110_3_0" dir="r" state="M"/>
    <connection from="-144" to="-111" fromLane="0" toLane="0" via=":110_4_0" dir="L" state="M"/>
    <connection from="-144" to="-141" fromLane="0" toLane="0" via=":110_5_0" dir="l" state="m"/>
    <connection from="-146" to="-111" fromLane="0" toLane="0" via=":110_0_0" dir="s" state="m"/>
    <connection from="-146" to="-141" fromLane="0" toLane="0" via=":110_1_0" dir="L" state="m"/>
    <connection from="-146" to="144" fromLane="0" toLane="0" via=":110_2_0" dir="l" state="m"/>
    <connection from="-147" to="-115" fromLane="0" toLane="0" via=":113_0_0" dir="r" state="M"/>
    <connection from="-147" to="-114" fromLane="0" toLane="0" via=":113_1_0" dir="R" state="m"/>
    <connection from="-147" to="149" fromLane="0" toLane="0" via=":113_2_0" dir="l" state="m"/>
    <connection from="-149" to="147" fromLane="0" toLane="0" via=":113_3_0" dir="r" state="m"/>
    <connection from="-149" to="-115" fromLane="0" toLane="1" via=":113_4_0" dir="R" state="m"/>
    <connection from="-149" to="-114" fromLane="0" toLane="0" via=":113_5_0" dir="s" state="m"/>
    <connection from="-15" to="-12" fromLane="0" toLane="0" via=":11_9_0" dir="r" state="m"/>
    <connection from="-15" to="18" fromLane="0" toLane="0" via=":11_10_0" dir="s" state="m"/>
    <connection from="-15" to="18" fromLane="0" toLane="1" via=":11_10_1" dir="s" state="m"/>
    <connection from="-15" to="21" fromLane="0" toLane="0" via=":11_12_0" dir="l" state="m"/>
    <connection from="-151" to="154" fromLane="0" toLane="0" via=":116_3_0" dir="r" state="M"/>
    <connection from="-151" to="-117" fromLane="0" toLane="0" via=":116_4_0" dir="L" state="M"/>
    <connection from="-151" to="-147" fromLane="1" toLane="0" via=":116_5_0" dir="l" state="M"/>
    <connection from="-154" to="-117" fromLane="0" toLane="0" via=":116_0_0" dir="s" state="m"/>
    <connection from="-154" to="-147" fromLane="0" toLane="0" via=":116_1_0" dir="L" state="m"/>
    <connection from="-154" to="151" fromLane="0" toLane="1" via=":116_2_0" dir="l" state="m"/>
    <connection from="-157" to="-120" fromLane="0" toLane="0" via=":118_0_0" dir="s" state="M"/>
    <connection from="-159" to="-123" fromLane="0" toLane="0" via=":122_4_0" dir="r" state="M"/>
    <connection from="-159" to="160" fromLane="0" toLane="0" via=":122_5_0" dir="s" state="="/>
    <connection from="-160" to="159" fromLane="0" toLane="0" via=":122_0_0" dir="s" state="M"/>
    <connection from="-160" to="-123" fromLane="0" toLane="0" via=":122_1_0" dir="l" state="="/>
    <connection from="-162" to="-129" fromLane="0" toLane="0" via=":124_0_0" dir="s" state="m"/>
    <connection from="-162" to="-126" fromLane="0" toLane="0" via=":124_1_0" dir="L" state="m"/>
    <connection from="-162" to="-159" fromLane="0" toLane="0" via=":124_2_0" dir="l" state="m"/>
    <connection from="-164" to="166" fromLane="0" toLane="0" via=":163_4_0" dir="L" state="m"/>
    <connection from="-164" to="168" fromLane="0" toLane="0" via=":163_5_0" dir="l" state="m"/>
    <connection from="-166" to="168" fromLane="0" toLane="0" via=":163_2_0" dir="r" state="M"/>
    <connection from="-166" to="164" fromLane="0" toLane="0" via=":163_3_0" dir="R" state="m"/>
    <connection from="-168" to="164" fromLane="0" toLane="0" via=":163_0_0" dir="r" state="M"/>
    <connection from="-168" to="166" fromLane="0" toLane="0" via=":163_1_0" dir="l" state="M"/>
    <connection from="-170" to="-135" fromLane="0" toLane="0" via=":131_0_0" dir="r" state="M"/>
    <connection from="-170" to="-133" fromLane="0" toLane="1" via=":131_1_0" dir="s" state="M"/>
    <connection from="-170" to="-164" fromLane="0" toLane="0" via=":131_2_0" dir="l" state="m"/>
    <connection from="-172" to="175" fromLane="0" toLane="0" via=":169_2_0" dir="r" state="M"/>
    <connection from="-172" to="-170" fromLane="1" toLane="0" via=":169_3_0" dir="l" state="M"/>
    <connection from="-175" to="-170" fromLane="0" toLane="0" via=":169_0_0" dir="L" state="m"/>
    <connection from="-175" to="172" fromLane="0" toLane="1" via=":169_1_0" dir="l" state="m"/>
    <connection from="-178" to="-144" fromLane="0" toLane="0" via=":137_0_0" dir="r" state="M"/>
    <connection from="-178" to="-142" fromLane="0" toLane="0" via=":137_1_0" dir="R" state="m"/>
    <connection from="-178" to="-139" fromLane="0" toLane="0" via=":137_2_0" dir="s" state="m"/>
    <connection from="-179" to="181" fromLane="0" toLane="0" via=":145_6_0" dir="r" state="M"/>
    <connection from="-179" to="184" fromLane="0" toLane="0" via=":145_7_0" dir="R" state="M"/>
    <connection from="-179" to="184" fromLane="1" toLane="1" via=":145_7_1" dir="R" state="M"/>
    <connection from="-179" to="-146" fromLane="1" toLane="0" via=":145_9_0" dir="l" state="m"/>
    <connection from="-18" to="21" fromLane="0" toLane="0" via=":11_3_0" dir="r" state="M"/>
    <connection from="-18" to="15" fromLane="0" toLane="0" via=":11_4_0" dir="s" state="M"/>
    <connection from="-18" to="-12" fromLane="1" toLane="0" via=":11_5_0" dir="l" state="M"/>
    <connection from="-181" to="184" fromLane="0" toLane="0" via=":145_3_0" dir="r" state="m"/>
    <connection from="-181" to="-146" fromLane="0" toLane="0" via=":145_4_0" dir="s" state="m"/>
    <connection from="-181" to="179" fromLane="0" toLane="1" via=":145_5_0" dir="l" state="m"/>
    <connection from="-184" to="-146" fromLane="0" toLane="0" via=":145_0_0" dir="r" state="M"/>
    <connection from="-184" to="179" fromLane="1" toLane="1" via=":145_1_0" dir="L" state="M"/>
    <connection from="-184" to="181" fromLane="1" toLane="0" via=":145_2_0" dir="l" state="m"/>
    <connection from="-186" to="-151" fromLane="0" toLane="0" via=":148_3_0" dir="r" state="M"/>
    <connection from="-186" to="-149" fromLane="0" toLane="0" via=":148_4_0" dir="R" state="m"/>
    <connection from="-186" to="187" fromLane="0" toLane="0" via=":148_5_0" dir="l" state="m"/>
    <connection from="-187" to="186" fromLane="0" toLane="0" via=":148_6_0" dir="r" state="m"/>
    <connection from="-187" to="-151" fromLane="0" toLane="1" via=":148_7_0" dir="r" state="m"/>
    <connection from="-187" to="-149" fromLane="0" toLane="0" via=":148_8_0" dir="s" state="m"/>
    <connection from="-190" to="-154" fromLane="0" toLane="0" via=":152_0_0" dir="s" state="m"/>
    <connection from="-190" to="-186" fromLane="0" toLane="0" via=":152_1_0" dir="l" state="m"/>
    <connection from="-192" to="-160" fromLane="0" toLane="0" via=":155_0_0" dir="r" state="M"/>
    <connection from="-192" to="-157" fromLane="0" toLane="0" via=":155_1_0" dir="s" state="="/>
    <connection from="-194" to="195" fromLane="0" toLane="0" via=":193_9_0" dir="s" state="m"/>
    <connection from="-194" to="197" fromLane="0" toLane="0" via=":193_10_0" dir="L" state="m"/>
    <connection from="-194" to="199" fromLane="0" toLane="0" via=":193_11_0" dir="l" state="m"/>
    <connection from="-195" to="197" fromLane="0" toLane="0" via=":193_6_0" dir="r" state="m"/>
    <connection from="-195" to="199" fromLane="0" toLane="0" via=":193_7_0" dir="R" state="m"/>
    <connection from="-195" to="194" fromLane="0" toLane="0" via=":193_8_0" dir="s" state="m"/>
    <connection from="-197" to="199" fromLane="0" toLane="0" via=":193_3_0" dir="r" state="M"/>
    <connection from="-197" to="194" fromLane="0" toLane="0" via=":193_4_0" dir="R" state="m"/>
    <connection from="-197" to="195" fromLane="0" toLane="0" via=":193_5_0" dir="l" state="m"/>
    <connection from="-199" to="194" fromLane="0" toLane="0" via=":193_0_0" dir="r" state="M"/>
    <connection from="-199" to="195" fromLane="0" toLane="0" via=":193_1_0" dir="s" state="M"/>
    <connection from="-199" to="197" fromLane="0" toLane="0" via=":193_2_0" dir="l" state="M"/>
    <connection from="-200" to="-162" fromLane="0" toLane="0" via=":161_0_0" dir="r" state="M"/>
    <connection from="-200" to="-194" fromLane="0" toLane="0" via=":161_1_0" dir="L" state="M"/>
    <connection from="-200" to="201" fromLane="1" toLane="0" via=":161_2_0" dir="l" state="M"/>
    <connection from="-201" to="200" fromLane="0" toLane="0" via=":161_3_0" dir="r" state="M"/>
    <connection from="-201" to="-162" fromLane="0" toLane="0" via=":161_4_0" dir="s" state="m"/>
    <connection from="-201" to="-194" fromLane="0" toLane="0" via=":161_5_0" dir="l" state="m"/>
    <connection from="-203" to="205" fromLane="0" toLane="0" via=":165_3_0" dir="r" state="m"/>
    <connection from="-203" to="-166" fromLane="0" toLane="0" via=":165_4_0" dir="L" state="m"/>
    <connection from="-203" to="-200" fromLane="0" toLane="1" via=":165_5_0" dir="l" state="m"/>
    <connection from="-205" to="-166" fromLane="0" toLane="0" via=":165_0_0" dir="s" state="m"/>
    <connection from="-205" to="-200" fromLane="0" toLane="1" via=":165_1_0" dir="L" state="m"/>
    <connection from="-205" to="203" fromLane="0" toLane="0" via=":165_2_0" dir="l" state="m"/>
    <connection from="-206" to="-172" fromLane="0" toLane="0" via=":167_0_0" dir="r" state="M"/>
    <connection from="-206" to="-168" fromLane="0" toLane="0" via=":167_1_0" dir="s" state="m"/>
    <connection from="-206" to="209" fromLane="0" toLane="0" via=":167_2_0" dir="l" state="m"/>
    <connection from="-209" to="206" fromLane="0" toLane="0" via=":167_3_0" dir="r" state="m"/>
    <connection from="-209" to="-172" fromLane="0" toLane="1" via=":167_4_0" dir="R" state="m"/>
    <connection from="-209" to="-168" fromLane="0" toLane="0" via=":167_5_0" dir="l" state="m"/>
    <connection from="-21" to="15" fromLane="0" toLane="0" via=":11_0_0" dir="r" state="m"/>
    <connection from="-21" to="-12" fromLane="0" toLane="0" via=":11_1_0" dir="L" state="m"/>
    <connection from="-21" to="18" fromLane="0" toLane="1" via=":11_2_0" dir="l" state="m"/>
    <connection from="-211" to="213" fromLane="0" toLane="0" via=":173_3_0" dir="r" state="M"/>
    <connection from="-211" to="-175" fromLane="0" toLane="0" via=":173_4_0" dir="L" state="m"/>
    <connection from="-211" to="-206" fromLane="0" toLane="0" via=":173_5_0" dir="l" state="m"/>
    <connection from="-213" to="-175" fromLane="0" toLane="0" via=":173_0_0" dir="s" state="M"/>
    <connection from="-213" to="-206" fromLane="1" toLane="0" via=":173_1_0" dir="L" state="m"/>
    <connection from="-213" to="211" fromLane="1" toLane="0" via=":173_2_0" dir="l" state="m"/>
    <connection from="-215" to="-179" fromLane="0" toLane="0" via=":176_0_0" dir="r" state="M"/>
    <connection from="-215" to="-179" fromLane="1" toLane="1" via=":176_0_1" dir="r" state="M"/>
    <connection from="-215" to="-178" fromLane="1" toLane="0" via=":176_2_0" dir="s" state="m"/>
    <connection from="-217" to="-181" fromLane="0" toLane="0" via=":180_0_0" dir="s" state="m"/>
    <connection from="-217" to="-215" fromLane="0" toLane="1" via=":180_1_0" dir="l" state="m"/>
    <connection from="-218" to="-187" fromLane="0" toLane="0" via=":182_0_0" dir="r" state="m"/>
    <connection from="-218" to="-184" fromLane="0" toLane="0" via=":182_1_0" dir="s" state="m"/>
    <connection from="-218" to="-184" fromLane="0" toLane="1" via=":182_1_1" dir="s" state="m"/>
    <connection from="-218" to="221" fromLane="0" toLane="0" via=":182_3_0" dir="l" state="m"/>
    <connection from="-221" to="218" fromLane="0" toLane="0" via=":182_4_0" dir="r" state="m"/>
    <connection from="-221" to="-187" fromLane="0" toLane="0" via=":182_5_0" dir="s" state="m"/>
    <connection from="-221" to="-184" fromLane="0" toLane="1" via=":182_6_0" dir="L" state="m"/>
    <connection from="-222" to="224" fromLane="0" toLane="0" via=":188_3_0" dir="r" state="m"/>
    <connection from="-222" to="-190" fromLane="0" toLane="0" via=":188_4_0" dir="L" state="m"/>
    <connection from="-222" to="-218" fromLane="0" toLane="0" via=":188_5_0" dir="l" state="m"/>
    <connection from="-224" to="-190" fromLane="0" toLane="0" via=":188_0_0" dir="s" state="M"/>
    <connection from="-224" to="-218" fromLane="0" toLane="0" via=":188_1_0" dir="L" state="m"/>
    <connection from="-224" to="222" fromLane="0" toLane="0" via=":188_2_0" dir="l" state="m"/>
    <connection from="-225" to="-195" fromLane="0" toLane="0" via=":191_0_0" dir="r" state="m"/>
    <connection from="-225" to="-192" fromLane="0" toLane="0" via=":191_1_0" dir="s" state="m"/>
    <connection from="-225" to="227" fromLane="0" toLane="0" via=":191_2_0" dir="l" state="m"/>
    <connection from="-227" to="225" fromLane="0" toLane="0" via=":191_3_0" dir="r" state="M"/>
    <connection from="-227" to="-195" fromLane="0" toLane="0" via=":191_4_0" dir="R" state="M"/>
    <connection from="-227" to="-192" fromLane="0" toLane="0" via=":191_5_0" dir="s" state="M"/>
    <connection from="-228" to="230" fromLane="0" toLane="0" via=":196_3_0" dir="r" state="m"/>
    <connection from="-228" to="-197" fromLane="0" toLane="0" via=":196_4_0" dir="L" state="m"/>
    <connection from="-228" to="-225" fromLane="0" toLane="0" via=":196_5_0" dir="l" state="m"/>
    <connection from="-230" to="-197" fromLane="0" toLane="0" via=":196_0_0" dir="s" state="M"/>
    <connection from="-230" to="-225" fromLane="0" toLane="0" via=":196_1_0" dir="L" state="m"/>
    <connection from="-230" to="228" fromLane="0" toLane="0" via=":196_2_0" dir="l" state="m"/>
    <connection from="-231" to="-203" fromLane="0" toLane="0" via=":198_0_0" dir="r" state="M"/>
    <connection from="-231" to="-201" fromLane="0" toLane="0" via=":198_1_0" dir="R" state="M"/>
    <connection from="-231" to="-199" fromLane="0" toLane="0" via=":198_2_0" dir="s" state="M"/>
    <connection from="-232" to="-205" fromLane="0" toLane="0" via=":204_9_0" dir="r" state="M"/>
    <connection from="-232" to="-231" fromLane="0" toLane="0" via=":204_10_0" dir="R" state="M"/>
    <connection from="-232" to="235" fromLane="0" toLane="0" via=":204_11_0" dir="s" state="M"/>
    <connection from="-235" to="232" fromLane="0" toLane="0" via=":204_0_0" dir="s" state="M"/>
    <connection from="-235" to="-205" fromLane="0" toLane="0" via=":204_1_0" dir="L" state="m"/>
    <connection from="-235" to="-231" fromLane="0" toLane="0" via=":204_2_0" dir="l" state="m"/>
    <connection from="-238" to="-211" fromLane="0" toLane="0" via=":207_0_0" dir="r" state="m"/>
    <connection from="-238" to="-209" fromLane="0" toLane="0" via=":207_1_0" dir="s" state="m"/>
    <connection from="-238" to="-232" fromLane="0" toLane="0" via=":207_2_0" dir="l" state="m"/>
    <connection from="-24" to="-15" fromLane="0" toLane="0" via=":13_0_0" dir="l" state="M"/>
    <connection from="-240" to="-213" fromLane="0" toLane="0" via=":212_11_0" dir="r" state="M"/>
    <connection from="-240" to="241" fromLane="1" toLane="0" via=":212_12_0" dir="s" state="m"/>
    <connection from="-240" to="243" fromLane="1" toLane="0" via=":212_13_0" dir="l" state="m"/>
    <connection from="-241" to="243" fromLane="0" toLane="0" via=":212_4_0" dir="r" state="m"/>
    <connection from="-241" to="240" fromLane="0" toLane="0" via=":212_5_0" dir="s" state="m"/>
    <connection from="-241" to="240" fromLane="0" toLane="1" via=":212_5_1" dir="s" state="m"/>
    <connection from="-241" to="-213" fromLane="0" toLane="1" via=":212_7_0" dir="l" state="m"/>
    <connection from="-243" to="240" fromLane="0" toLane="0" via=":212_0_0" dir="r" state="M"/>
    <connection from="-243" to="-213" fromLane="0" toLane="0" via=":212_1_0" dir="s" state="m"/>
    <connection from="-243" to="-213" fromLane="0" toLane="1" via=":212_1_1" dir="s" state="m"/>
    <connection from="-243" to="241" fromLane="0" toLane="0" via=":212_3_0" dir="l" state="m"/>
    <connection from="-245" to="-217" fromLane="0" toLane="0" via=":216_0_0" dir="r" state="M"/>
    <connection from="-245" to="-240" fromLane="0" toLane="1" via=":216_1_0" dir="s" state="M"/>
    <connection from="-245" to="248" fromLane="0" toLane="0" via=":216_2_0" dir="l" state="m"/>
    <connection from="-248" to="245" fromLane="0" toLane="0" via=":216_3_0" dir="r" state="m"/>
    <connection from="-248" to="-217" fromLane="0" toLane="0" via=":216_4_0" dir="R" state="m"/>
    <connection from="-248" to="-240" fromLane="0" toLane="1" via=":216_5_0" dir="l" state="m"/>
    <connection from="-250" to="253" fromLane="0" toLane="0" via=":244_6_0" dir="r" state="M"/>
    <connection from="-250" to="256" fromLane="0" toLane="0" via=":244_7_0" dir="s" state="="/>
    <connection from="-250" to="-245" fromLane="0" toLane="0" via=":244_8_0" dir="l" state="="/>
    <connection from="-253" to="256" fromLane="0" toLane="0" via=":244_3_0" dir="r" state="M"/>
    <connection from="-253" to="-245" fromLane="0" toLane="0" via=":244_4_0" dir="L" state="="/>
    <connection from="-253" to="250" fromLane="0" toLane="0" via=":244_5_0" dir="l" state="="/>
    <connection from="-256" to="-245" fromLane="0" toLane="0" via=":244_0_0" dir="R" state="M"/>
    <connection from="-256" to="250" fromLane="0" toLane="0" via=":244_1_0" dir="s" state="="/>
    <connection from="-256" to="253" fromLane="0" toLane="0" via=":244_2_0" dir="l" state="="/>
    <connection from="-257" to="-222" fromLane="0" toLane="0" via=":219_0_0" dir="r" state="m"/>
    <connection from="-257" to="-221" fromLane="0" toLane="0" via=":219_1_0" dir="s" state="m"/>
    <connection from="-257" to="258" fromLane="0" toLane="1" via=":219_2_0" dir="l" state="m"/>
    <connection from="-258" to="257" fromLane="0" toLane="0" via=":219_3_0" dir="r" state="M"/>
    <connection from="-258" to="-222" fromLane="0" toLane="0" via=":219_4_0" dir="R" state="M"/>
    <connection from="-258" to="-221" fromLane="1" toLane="0" via=":219_5_0" dir="s" state="m"/>
    <connection from="-260" to="-224" fromLane="0" toLane="0" via=":223_0_0" dir="s" state="M"/>
    <connection from="-260" to="-257" fromLane="0" toLane="0" via=":223_1_0" dir="L" state="m"/>
    <connection from="-262" to="-228" fromLane="0" toLane="0" via=":226_0_0" dir="r" state="M"/>
    <connection from="-262" to="-227" fromLane="0" toLane="0" via=":226_1_0" dir="R" state="M"/>
    <connection from="-262" to="264" fromLane="0" toLane="0" via=":226_2_0" dir="l" state="M"/>
    <connection from="-264" to="262" fromLane="0" toLane="0" via=":226_3_0" dir="r" state="M"/>
    <connection from="-264" to="-228" fromLane="0" toLane="0" via=":226_4_0" dir="r" state="m"/>
    <connection from="-264" to="-227" fromLane="0" toLane="0" via=":226_5_0" dir="s" state="m"/>
    <connection from="-265" to="-230" fromLane="0" toLane="0" via=":229_0_0" dir="s" state="M"/>
    <connection from="-265" to="-262" fromLane="0" toLane="0" via=":229_1_0" dir="l" state="="/>
    <connection from="-268" to="-235" fromLane="0" toLane="0" via=":233_0_0" dir="r" state="m"/>
    <connection from="-268" to="270" fromLane="0" toLane="0" via=":233_1_0" dir="l" state="m"/>
    <connection from="-27" to="28" fromLane="0" toLane="0" via=":25_4_0" dir="s" state="M"/>
    <connection from="-27" to="30" fromLane="0" toLane="1" via=":25_5_0" dir="L" state="M"/>
    <connection from="-270" to="268" fromLane="0" toLane="0" via=":233_2_0" dir="r" state="M"/>
    <connection from="-270" to="-235" fromLane="0" toLane="0" via=":233_3_0" dir="s" state="M"/>
    <connection from="-271" to="-268" fromLane="0" toLane="0" via=":266_4_0" dir="r" state="M"/>
    <connection from="-271" to="274" fromLane="0" toLane="0" via=":266_5_0" dir="l" state="="/>
    <connection from="-274" to="271" fromLane="0" toLane="0" via=":266_0_0" dir="r" state="M"/>
    <connection from="-274" to="-268" fromLane="0" toLane="0" via=":266_1_0" dir="l" state="="/>
    <connection from="-277" to="-241" fromLane="0" toLane="0" via=":236_0_0" dir="r" state="M"/>
    <connection from="-277" to="-238" fromLane="0" toLane="0" via=":236_1_0" dir="R" state="M"/>
    <connection from="-277" to="-271" fromLane="0" toLane="0" via=":236_2_0" dir="l" state="M"/>
    <connection from="-278" to="280" fromLane="0" toLane="0" via=":242_6_0" dir="r" state="M"/>
    <connection from="-278" to="282" fromLane="0" toLane="0" via=":242_7_0" dir="s" state="M"/>
    <connection from="-278" to="-243" fromLane="1" toLane="0" via=":242_8_0" dir="l" state="m"/>
    <connection from="-28" to="30" fromLane="0" toLane="0" via=":25_2_0" dir="r" state="M"/>
    <connection from="-28" to="27" fromLane="0" toLane="0" via=":25_3_0" dir="s" state="m"/>
    <connection from="-280" to="282" fromLane="0" toLane="0" via=":242_3_0" dir="r" state="m"/>
    <connection from="-280" to="-243" fromLane="0" toLane="0" via=":242_4_0" dir="s" state="m"/>
    <connection from="-280" to="278" fromLane="0" toLane="1" via=":242_5_0" dir="l" state="m"/>
    <connection from="-282" to="-243" fromLane="0" toLane="0" via=":242_0_0" dir="r" state="M"/>
    <connection from="-282" to="278" fromLane="0" toLane="1" via=":242_1_0" dir="s" state="M"/>
    <connection from="-282" to="280" fromLane="0" toLane="0" via=":242_2_0" dir="l" state="m"/>
    <connection from="-283" to="-250" fromLane="0" toLane="0" via=":246_0_0" dir="r" state="m"/>
    <connection from="-283" to="-248" fromLane="0" toLane="0" via=":246_1_0" dir="R" state="m"/>
    <connection from="-283" to="284" fromLane="0" toLane="0" via=":246_2_0" dir="l" state="m"/>
    <connection from="-284" to="283" fromLane="0" toLane="0" via=":246_3_0" dir="r" state="M"/>
    <connection from="-284" to="-250" fromLane="0" toLane="0" via=":246_4_0" dir="R" state="M"/>
    <connection from="-284" to="-248" fromLane="0" toLane="0" via=":246_5_0" dir="s" state="M"/>
    <connection from="-285" to="-253" fromLane="0" toLane="0" via=":251_9_0" dir="r" state="M"/>
    <connection from="-285" to="-283" fromLane="0" toLane="0" via=":251_10_0" dir="R" state="="/>
    <connection from="-285" to="288" fromLane="0" toLane="0" via=":251_11_0" dir="l" state="="/>
    <connection from="-288" to="285" fromLane="0" toLane="0" via=":251_0_0" dir="r" state="M"/>
    <connection from="-288" to="-253" fromLane="0" toLane="0" via=":251_1_0" dir="R" state="="/>
    <connection from="-288" to="-283" fromLane="0" toLane="0" via=":251_2_0" dir="s" state="="/>
    <connection from="-289" to="-258" fromLane="0" toLane="0" via=":254_0_0" dir="s" state="M"/>
    <connection from="-289" to="-258" fromLane="1" toLane="1" via=":254_0_1" dir="s" state="M"/>
    <connection from="-289" to="-256" fromLane="1" toLane="0" via=":254_2_0" dir="L" state="m"/>
    <connection from="-289" to="-285" fromLane="1" toLane="0" via=":254_3_0" dir="l" state="m"/>
    <connection from="-290" to="292" fromLane="0" toLane="0" via=":259_2_0" dir="r" state="M"/>
    <connection from="-290" to="-260" fromLane="0" toLane="0" via=":259_3_0" dir="l" state="M"/>
    <connection from="-292" to="-260" fromLane="0" toLane="0" via=":259_0_0" dir="s" state="m"/>
    <connection from="-292" to="290" fromLane="0" toLane="0" via=":259_1_0" dir="l" state="m"/>
    <connection from="-295" to="-265" fromLane="0" toLane="0" via=":263_0_0" dir="r" state="M"/>
    <connection from="-295" to="-264" fromLane="0" toLane="0" via=":263_1_0" dir="R" state="M"/>
    <connection from="-295" to="298" fromLane="1" toLane="0" via=":263_2_0" dir="l" state="M"/>
    <connection from="-298" to="295" fromLane="0" toLane="0" via=":263_3_0" dir="r" state="M"/>
    <connection from="-298" to="-265" fromLane="0" toLane="0" via=":263_4_0" dir="R" state="m"/>
    <connection from="-298" to="-264" fromLane="0" toLane="0" via=":263_5_0" dir="s" state="m"/>
    <connection from="-299" to="-295" fromLane="0" toLane="0" via=":293_9_0" dir="r" state="M"/>
    <connection from="-299" to="301" fromLane="0" toLane="0" via=":293_10_0" dir="L" state="m"/>
    <connection from="-299" to="304" fromLane="0" toLane="0" via=":293_11_0" dir="l" state="m"/>
    <connection from="-3" to="5" fromLane="0" toLane="0" via=":1_0_0" dir="l" state="M"/>
    <connection from="-30" to="27" fromLane="0" toLane="0" via=":25_0_0" dir="s" state="M"/>
    <connection from="-30" to="28" fromLane="1" toLane="0" via=":25_1_0" dir="l" state="m"/>
    <connection from="-301" to="304" fromLane="0" toLane="0" via=":293_3_0" dir="r" state="M"/>
    <connection from="-301" to="299" fromLane="0" toLane="0" via=":293_4_0" dir="R" state="M"/>
    <connection from="-301" to="-295" fromLane="0" toLane="1" via=":293_5_0" dir="s" state="M"/>
    <connection from="-304" to="299" fromLane="0" toLane="0" via=":293_0_0" dir="r" state="m"/>
    <connection from="-304" to="-295" fromLane="0" toLane="1" via=":293_1_0" dir="s" state="m"/>
    <connection from="-304" to="301" fromLane="0" toLane="0" via=":293_2_0" dir="l" state="m"/>
    <connection from="-305" to="-270" fromLane="0" toLane="0" via=":269_0_0" dir="s" state="m"/>
    <connection from="-305" to="-299" fromLane="0" toLane="0" via=":269_1_0" dir="l" state="m"/>
    <connection from="-306" to="-274" fromLane="0" toLane="0" via=":272_9_0" dir="r" state="M"/>
    <connection from="-306" to="308" fromLane="0" toLane="0" via=":272_10_0" dir="s" state="="/>
    <connection from="-306" to="311" fromLane="0" toLane="0" via=":272_11_0" dir="l" state="="/>
    <connection from="-308" to="311" fromLane="0" toLane="0" via=":272_3_0" dir="R" state="M"/>
    <connection from="-308" to="306" fromLane="0" toLane="0" via=":272_4_0" dir="s" state="="/>
    <connection from="-308" to="-274" fromLane="0" toLane="0" via=":272_5_0" dir="l" state="="/>
    <connection from="-311" to="306" fromLane="0" toLane="0" via=":272_0_0" dir="r" state="M"/>
    <connection from="-311" to="-274" fromLane="0" toLane="0" via=":272_1_0" dir="R" state="="/>
    <connection from="-311" to="308" fromLane="0" toLane="0" via=":272_2_0" dir="s" state="="/>
    <connection from="-313" to="-278" fromLane="0" toLane="0" via=":275_0_0" dir="r" state="M"/>
    <connection from="-313" to="-277" fromLane="0" toLane="0" via=":275_1_0" dir="s" state="m"/>
    <connection from="-313" to="-306" fromLane="0" toLane="0" via=":275_2_0" dir="l" state="m"/>
    <connection from="-314" to="317" fromLane="0" toLane="0" via=":279_3_0" dir="r" state="m"/>
    <connection from="-314" to="-280" fromLane="0" toLane="0" via=":279_4_0" dir="L" state="m"/>
    <connection from="-314" to="-313" fromLane="0" toLane="0" via=":279_5_0" dir="l" state="m"/>
    <connection from="-317" to="-280" fromLane="0" toLane="0" via=":279_0_0" dir="s" state="M"/>
    <connection from="-317" to="-313" fromLane="0" toLane="0" via=":279_1_0" dir="L" state="M"/>
    <connection from="-317" to="314" fromLane="0" toLane="0" via=":279_2_0" dir="l" state="m"/>
    <connection from="-319" to="-284" fromLane="0" toLane="0" via=":281_0_0" dir="r" state="m"/>
    <connection from="-319" to="-282" fromLane="0" toLane="0" via=":281_1_0" dir="s" state="m"/>
    <connection from="-319" to="321" fromLane="0" toLane="0" via=":281_2_0" dir="l" state="m"/>
    <connection from="-32" to="-27" fromLane="0" toLane="0" via=":26_0_0" dir="L" state="M"/>
    <connection from="-32" to="35" fromLane="1" toLane="0" via=":26_1_0" dir="l" state="M"/>
    <connection from="-321" to="319" fromLane="0" toLane="0" via=":281_3_0" dir="r" state="m"/>
    <connection from="-321" to="-284" fromLane="0" toLane="0" via=":281_4_0" dir="s" state="m"/>
    <connection from="-321" to="-282" fromLane="0" toLane="0" via=":281_5_0" dir="l" state="m"/>
    <connection from="-322" to="324" fromLane="0" toLane="0" via=":318_6_0" dir="r" state="M"/>
    <connection from="-322" to="327" fromLane="0" toLane="0" via=":318_7_0" dir="R" state="m"/>
    <connection from="-322" to="-319" fromLane="0" toLane="0" via=":318_8_0" dir="l" state="m"/>
    <connection from="-324" to="327" fromLane="0" toLane="0" via=":318_3_0" dir="r" state="M"/>
    <connection from="-324" to="-319" fromLane="0" toLane="0" via=":318_4_0" dir="L" state="M"/>
    <connection from="-324" to="322" fromLane="1" toLane="0" via=":318_5_0" dir="l" state="M"/>
    <connection from="-327" to="-319" fromLane="0" toLane="0" via=":318_0_0" dir="s" state="m"/>
    <connection from="-327" to="322" fromLane="0" toLane="0" via=":318_1_0" dir="L" state="m"/>
    <connection from="-327" to="324" fromLane="0" toLane="1" via=":318_2_0" dir="l" state="m"/>
    <connection from="-328" to="331" fromLane="0" toLane="0" via=":291_2_0" dir="r" state="M"/>
    <connection from="-328" to="-292" fromLane="0" toLane="0" via=":291_3_0" dir="l" state="M"/>
    <connection from="-331" to="-292" fromLane="0" toLane="0" via=":291_0_0" dir="s" state="m"/>
    <connection from="-331" to="328" fromLane="0" toLane="0" via=":291_1_0" dir="l" state="m"/>
    <connection from="-333" to="-298" fromLane="0" toLane="0" via=":296_1_0" dir="r" state="M"/>
    <connection from="-334" to="-301" fromLane="0" toLane="0" via=":300_4_0" dir="r" state="M"/>
    <connection from="-334" to="-333" fromLane="1" toLane="0" via=":300_5_0" dir="R" state="M"/>
    <connection from="-337" to="337" fromLane="0" toLane="0" via=":335_0_0" dir="t" state="M"/>
    <connection from="-338" to="-314" fromLane="0" toLane="0" via=":309_0_0" dir="r" state="M"/>
    <connection from="-338" to="-311" fromLane="0" toLane="0" via=":309_1_0" dir="s" state="M"/>
    <connection from="-338" to="-337" fromLane="0" toLane="0" via=":309_2_0" dir="L" state="m"/>
    <connection from="-340" to="-317" fromLane="0" toLane="0" via=":315_4_0" dir="r" state="M"/>
    <connection from="-340" to="-338" fromLane="0" toLane="0" via=":315_5_0" dir="R" state="="/>
    <connection from="-342" to="-322" fromLane="0" toLane="0" via=":320_0_0" dir="r" state="M"/>
    <connection from="-342" to="-321" fromLane="0" toLane="0" via=":320_1_0" dir="R" state="m"/>
    <connection from="-342" to="-340" fromLane="0" toLane="0" via=":320_2_0" dir="s" state="m"/>
    <connection from="-343" to="-324" fromLane="0" toLane="0" via=":323_4_0" dir="r" state="M"/>
    <connection from="-343" to="-342" fromLane="0" toLane="0" via=":323_5_0" dir="R" state="m"/>
    <connection from="-345" to="-328" fromLane="0" toLane="0" via=":325_0_0" dir="r" state="m"/>
    <connection from="-345" to="-327" fromLane="0" toLane="0" via=":325_1_0" dir="R" state="m"/>
    <connection from="-345" to="-343" fromLane="0" toLane="0" via=":325_2_0" dir="s" state="m"/>
    <connection from="-35" to="32" fromLane="0" toLane="0" via=":26_2_0" dir="r" state="M"/>
    <connection from="-35" to="-27" fromLane="0" toLane="0" via=":26_3_0" dir="l" state="m"/>
    <connection from="-37" to="-32" fromLane="0" toLane="0" via=":31_11_0" dir="r" state="m"/>
    <connection from="-37" to="39" fromLane="0" toLane="0" via=":31_12_0" dir="s" state="m"/>
    <connection from="-37" to="41" fromLane="0" toLane="1" via=":31_13_0" dir="l" state="m"/>
    <connection from="-39" to="41" fromLane="0" toLane="0" via=":31_4_0" dir="r" state="m"/>
    <connection from="-39" to="37" fromLane="0" toLane="0" via=":31_5_0" dir="s" state="m"/>
    <connection from="-39" to="-32" fromLane="0" toLane="1" via=":31_6_0" dir="l" state="m"/>
    <connection from="-41" to="37" fromLane="0" toLane="0" via=":31_0_0" dir="r" state="M"/>
    <connection from="-41" to="-32" fromLane="0" toLane="0" via=":31_1_0" dir="s" state="M"/>
    <connection from="-41" to="-32" fromLane="1" toLane="1" via=":31_1_1" dir="s" state="M"/>
    <connection from="-41" to="39" fromLane="1" toLane="0" via=":31_3_0" dir="l" state="m"/>
    <connection from="-44" to="-37" fromLane="0" toLane="0" via=":36_0_0" dir="L" state="M"/>
    <connection from="-44" to="46" fromLane="0" toLane="0" via=":36_1_0" dir="l" state="="/>
    <connection from="-46" to="44" fromLane="0" toLane="0" via=":36_2_0" dir="r" state="M"/>
    <connection from="-46" to="-37" fromLane="0" toLane="0" via=":36_3_0" dir="l" state="="/>
    <connection from="-48" to="51" fromLane="0" toLane="0" via=":42_2_0" dir="r" state="m"/>
    <connection from="-48" to="-44" fromLane="0" toLane="0" via=":42_3_0" dir="l" state="m"/>
    <connection from="-5" to="3" fromLane="0" toLane="0" via=":1_1_0" dir="r" state="M"/>
    <connection from="-51" to="-44" fromLane="0" toLane="0" via=":42_0_0" dir="L" state="M"/>
    <connection from="-51" to="48" fromLane="0" toLane="0" via=":42_1_0" dir="l" state="m"/>
    <connection from="-53" to="-5" fromLane="0" toLane="0" via=":4_0_0" dir="s" state="M"/>
    <connection from="-54" to="-10" fromLane="0" toLane="0" via=":8_11_0" dir="r" state="M"/>
    <connection from="-54" to="56" fromLane="0" toLane="0" via=":8_12_0" dir="L" state="M"/>
    <connection from="-54" to="56" fromLane="1" toLane="1" via=":8_12_1" dir="L" state="M"/>
    <connection from="-54" to="58" fromLane="1" toLane="1" via=":8_14_0" dir="l" state="m"/>
    <connection from="-56" to="58" fromLane="0" toLane="0" via=":8_3_0" dir="r" state="M"/>
    <connection from="-56" to="54" fromLane="0" toLane="0" via=":8_4_0" dir="R" state="M"/>
    <connection from="-56" to="54" fromLane="1" toLane="1" via=":8_4_1" dir="R" state="M"/>
    <connection from="-56" to="-10" fromLane="1" toLane="0" via=":8_6_0" dir="s" state="m"/>
    <connection from="-58" to="54" fromLane="0" toLane="0" via=":8_0_0" dir="r" state="m"/>
    <connection from="-58" to="-10" fromLane="0" toLane="0" via=":8_1_0" dir="s" state="m"/>
    <connection from="-58" to="56" fromLane="1" toLane="1" via=":8_2_0" dir="l" state="m"/>
    <connection from="-59" to="-18" fromLane="0" toLane="0" via=":16_0_0" dir="r" state="m"/>
    <connection from="-59" to="-54" fromLane="0" toLane="1" via=":16_1_0" dir="s" state="m"/>
    <connection from="-59" to="60" fromLane="0" toLane="1" via=":16_2_0" dir="l" state="m"/>
    <connection from="-60" to="59" fromLane="0" toLane="0" via=":16_3_0" dir="r" state="m"/>
    <connection from="-60" to="-18" fromLane="0" toLane="0" via=":16_4_0" dir="R" state="m"/>
    <connection from="-60" to="-18" fromLane="1" toLane="1" via=":16_4_1" dir="R" state="m"/>
    <connection from="-60" to="-54" fromLane="1" toLane="1" via=":16_6_0" dir="l" state="m"/>
    <connection from="-62" to="65" fromLane="0" toLane="0" via=":19_3_0" dir="r" state="M"/>
    <connection from="-62" to="-21" fromLane="0" toLane="0" via=":19_4_0" dir="s" state="m"/>
    <connection from="-62" to="-59" fromLane="0" toLane="0" via=":19_5_0" dir="l" state="m"/>
    <connection from="-65" to="-21" fromLane="0" toLane="0" via=":19_0_0" dir="s" state="M"/>
    <connection from="-65" to="-59" fromLane="1" toLane="0" via=":19_1_0" dir="L" state="m"/>
    <connection from="-65" to="62" fromLane="1" toLane="0" via=":19_2_0" dir="l" state="m"/>
    <connection from="-67" to="-28" fromLane="0" toLane="0" via=":22_0_0" dir="r" state="M"/>
    <connection from="-67" to="-24" fromLane="0" toLane="1" via=":22_1_0" dir="s" state="M"/>
    <connection from="-67" to="69" fromLane="0" toLane="0" via=":22_2_0" dir="l" state="m"/>
    <connection from="-69" to="67" fromLane="0" toLane="0" via=":22_3_0" dir="r" state="m"/>
    <connection from="-69" to="-28" fromLane="0" toLane="0" via=":22_4_0" dir="R" state="m"/>
    <connection from="-69" to="-24" fromLane="0" toLane="1" via=":22_5_0" dir="l" state="m"/>
    <connection from="-7" to="-3" fromLane="0" toLane="0" via=":2_4_0" dir="r" state="M"/>
    <connection from="-7" to="10" fromLane="0" toLane="0" via=":2_5_0" dir="l" state="m"/>
    <connection from="-70" to="72" fromLane="0" toLane="0" via=":29_3_0" dir="r" state="m"/>
    <connection from="-70" to="-30" fromLane="0" toLane="1" via=":29_4_0" dir="L" state="m"/>
    <connection from="-70" to="-67" fromLane="0" toLane="0" via=":29_5_0" dir="l" state="m"/>
    <connection from="-72" to="-30" fromLane="0" toLane="0" via=":29_0_0" dir="R" state="M"/>
    <connection from="-72" to="-67" fromLane="0" toLane="0" via=":29_1_0" dir="s" state="m"/>
    <connection from="-72" to="70" fromLane="0" toLane="0" via=":29_2_0" dir="l" state="m"/>
    <connection from="-75" to="-39" fromLane="0" toLane="0" via=":33_0_0" dir="r" state="M"/>
    <connection from="-75" to="-35" fromLane="0" toLane="0" via=":33_1_0" dir="s" state="M"/>
    <connection from="-77" to="80" fromLane="0" toLane="0" via=":76_5_0" dir="r" state="M"/>
    <connection from="-77" to="82" fromLane="0" toLane="0" via=":76_6_0" dir="R" state="M"/>
    <connection from="-77" to="82" fromLane="1" toLane="1" via=":76_6_1" dir="R" state="M"/>
    <connection from="-80" to="82" fromLane="0" toLane="0" via=":76_3_0" dir="r" state="m"/>
    <connection from="-80" to="77" fromLane="0" toLane="1" via=":76_4_0" dir="l" state="m"/>
    <connection from="-82" to="77" fromLane="0" toLane="0" via=":76_0_0" dir="L" state="M"/>
    <connection from="-82" to="77" fromLane="1" toLane="1" via=":76_0_1" dir="L" state="M"/>
    <connection from="-82" to="80" fromLane="1" toLane="0" via=":76_2_0" dir="l" state="m"/>
    <connection from="-84" to="-48" fromLane="0" toLane="0" via=":40_0_0" dir="r" state="m"/>
    <connection from="-84" to="-46" fromLane="0" toLane="0" via=":40_1_0" dir="s" state="M"/>
    <connection from="-84" to="-41" fromLane="1" toLane="1" via=":40_2_0" dir="L" state="m"/>
    <connection from="-85" to="88" fromLane="0" toLane="0" via=":49_3_0" dir="r" state="m"/>
    <connection from="-85" to="-51" fromLane="0" toLane="0" via=":49_4_0" dir="s" state="m"/>
    <connection from="-85" to="-84" fromLane="0" toLane="1" via=":49_5_0" dir="l" state="m"/>
    <connection from="-88" to="-51" fromLane="0" toLane="0" via=":49_0_0" dir="s" state="m"/>
    <connection from="-88" to="-84" fromLane="0" toLane="1" via=":49_1_0" dir="L" state="m"/>
    <connection from="-88" to="85" fromLane="0" toLane="0" via=":49_2_0" dir="l" state="m"/>
    <connection from="-89" to="-53" fromLane="0" toLane="0" via=":52_0_0" dir="s" state="m"/>
    <connection from="-89" to="-53" fromLane="0" toLane="1" via=":52_0_1" dir="s" state="m"/>
    <connection from="-89" to="91" fromLane="0" toLane="1" via=":52_2_0" dir="l" state="m"/>
    <connection from="-91" to="89" fromLane="0" toLane="0" via=":52_3_0" dir="r" state="M"/>
    <connection from="-91" to="-53" fromLane="0" toLane="0" via=":52_4_0" dir="l" state="M"/>
    <connection from="-91" to="-53" fromLane="1" toLane="1" via=":52_4_1" dir="l" state="M"/>
    <connection from="-92" to="94" fromLane="0" toLane="0" via=":55_4_0" dir="r" state="m"/>
    <connection from="-92" to="-56" fromLane="0" toLane="1" via=":55_5_0" dir="L" state="m"/>
    <connection from="-92" to="-89" fromLane="0" toLane="0" via=":55_6_0" dir="l" state="m"/>
    <connection from="-94" to="-56" fromLane="0" toLane="0" via=":55_0_0" dir="s" state="M"/>
    <connection from="-94" to="-56" fromLane="1" toLane="1" via=":55_0_1" dir="s" state="M"/>
    <connection from="-94" to="-89" fromLane="1" toLane="0" via=":55_2_0" dir="L" state="m"/>
    <connection from="-94" to="92" fromLane="1" toLane="0" via=":55_3_0" dir="l" state="m"/>
    <connection from="-97" to="-62" fromLane="0" toLane="0" via=":57_0_0" dir="r" state="m"/>
    <connection from="-97" to="-60" fromLane="0" toLane="0" via=":57_1_0" dir="s" state="m"/>
    <connection from="-97" to="-60" fromLane="0" toLane="1" via=":57_1_1" dir="s" state="m"/>
    <connection from="-97" to="-58" fromLane="0" toLane="1" via=":57_3_0" dir="L" state="m"/>
    <connection from="-99" to="-65" fromLane="0" toLane="0" via=":63_6_0" dir="r" state="m"/>
    <connection from="-99" to="101" fromLane="0" toLane="1" via=":63_7_0" dir="l" state="m"/>
    <connection from="10" to="56" fromLane="0" toLane="0" via=":8_7_0" dir="R" state="m"/>
    <connection from="10" to="58" fromLane="0" toLane="0" via=":8_8_0" dir="s" state="m"/>
    <connection from="10" to="58" fromLane="0" toLane="1" via=":8_8_1" dir="s" state="m"/>
    <connection from="10" to="54" fromLane="0" toLane="1" via=":8_10_0" dir="l" state="m"/>
    <connection from="101" to="-128" fromLane="0" toLane="0" via=":100_8_0" dir="r" state="M"/>
    <connection from="101" to="133" fromLane="0" toLane="0" via=":100_9_0" dir="L" state="="/>
    <connection from="101" to="133" fromLane="1" toLane="1" via=":100_9_1" dir="L" state="="/>
    <connection from="101" to="130" fromLane="1" toLane="1" via=":100_11_0" dir="l" state="="/>
    <connection from="104" to="-130" fromLane="0" toLane="0" via=":102_9_0" dir="s" state="M"/>
    <connection from="104" to="135" fromLane="0" toLane="0" via=":102_10_0" dir="L" state="m"/>
    <connection from="104" to="134" fromLane="0" toLane="0" via=":102_11_0" dir="l" state="m"/>
    <connection from="106" to="-134" fromLane="0" toLane="0" via=":105_6_0" dir="r" state="M"/>
    <connection from="106" to="139" fromLane="0" toLane="0" via=":105_7_0" dir="L" state="M"/>
    <connection from="106" to="136" fromLane="1" toLane="0" via=":105_8_0" dir="l" state="M"/>
    <connection from="108" to="-136" fromLane="0" toLane="0" via=":107_9_0" dir="r" state="m"/>
    <connection from="108" to="142" fromLane="0" toLane="0" via=":107_10_0" dir="R" state="m"/>
    <connection from="108" to="141" fromLane="0" toLane="0" via=":107_11_0" dir="s" state="m"/>
    <connection from="109" to="111" fromLane="0" toLane="0" via=":78_2_0" dir="r" state="M"/>
    <connection from="109" to="-80" fromLane="1" toLane="0" via=":78_3_0" dir="l" state="M"/>
    <connection from="111" to="-141" fromLane="0" toLane="0" via=":110_9_0" dir="r" state="M"/>
    <connection from="111" to="144" fromLane="0" toLane="0" via=":110_10_0" dir="R" state="M"/>
    <connection from="111" to="146" fromLane="0" toLane="0" via=":110_11_0" dir="s" state="m"/>
    <connection from="112" to="115" fromLane="0" toLane="0" via=":86_6_0" dir="r" state="M"/>
    <connection from="112" to="117" fromLane="0" toLane="0" via=":86_7_0" dir="s" state="m"/>
    <connection from="112" to="-88" fromLane="0" toLane="0" via=":86_8_0" dir="l" state="m"/>
    <connection from="114" to="149" fromLane="0" toLane="0" via=":113_6_0" dir="s" state="m"/>
    <connection from="114" to="147" fromLane="0" toLane="0" via=":113_7_0" dir="L" state="m"/>
    <connection from="114" to="-115" fromLane="0" toLane="1" via=":113_8_0" dir="l" state="m"/>
    <connection from="115" to="-114" fromLane="0" toLane="0" via=":113_9_0" dir="r" state="M"/>
    <connection from="115" to="149" fromLane="0" toLane="0" via=":113_10_0" dir="L" state="M"/>
    <connection from="115" to="147" fromLane="1" toLane="0" via=":113_11_0" dir="l" state="M"/>
    <connection from="117" to="-147" fromLane="0" toLane="0" via=":116_9_0" dir="r" state="m"/>
    <connection from="117" to="151" fromLane="0" toLane="1" via=":116_10_0" dir="R" state="m"/>
    <connection from="117" to="154" fromLane="0" toLane="0" via=":116_11_0" dir="s" state="m"/>
    <connection from="12" to="18" fromLane="0" toLane="0" via=":11_6_0" dir="r" state="M"/>
    <connection from="12" to="21" fromLane="0" toLane="0" via=":11_7_0" dir="R" state="m"/>
    <connection from="12" to="15" fromLane="0" toLane="0" via=":11_8_0" dir="l" state="m"/>
    <connection from="120" to="157" fromLane="0" toLane="0" via=":118_1_0" dir="s" state="M"/>
    <connection from="121" to="129" fromLane="0" toLane="0" via=":95_3_0" dir="r" state="M"/>
    <connection from="121" to="128" fromLane="0" toLane="1" via=":95_4_0" dir="s" state="M"/>
    <connection from="121" to="-97" fromLane="0" toLane="0" via=":95_5_0" dir="L" state="m"/>
    <connection from="123" to="160" fromLane="0" toLane="0" via=":122_2_0" dir="r" state="M"/>
    <connection from="123" to="159" fromLane="0" toLane="0" via=":122_3_0" dir="l" state="="/>
    <connection from="126" to="-159" fromLane="0" toLane="0" via=":124_6_0" dir="r" state="m"/>
    <connection from="126" to="162" fromLane="0" toLane="0" via=":124_7_0" dir="s" state="m"/>
    <connection from="126" to="-129" fromLane="0" toLane="0" via=":124_8_0" dir="l" state="m"/>
    <connection from="128" to="133" fromLane="0" toLane="0" via=":100_4_0" dir="R" state="M"/>
    <connection from="128" to="130" fromLane="0" toLane="0" via=":100_5_0" dir="s" state="="/>
    <connection from="128" to="130" fromLane="1" toLane="1" via=":100_5_1" dir="s" state="="/>
    <connection from="128" to="-101" fromLane="1" toLane="1" via=":100_7_0" dir="l" state="="/>
    <connection from="129" to="-126" fromLane="0" toLane="0" via=":124_9_0" dir="r" state="M"/>
    <connection from="129" to="-159" fromLane="0" toLane="0" via=":124_10_0" dir="R" state="M"/>
    <connection from="129" to="162" fromLane="0" toLane="0" via=":124_11_0" dir="s" state="m"/>
    <connection from="130" to="135" fromLane="0" toLane="0" via=":102_6_0" dir="r" state="M"/>
    <connection from="130" to="134" fromLane="0" toLane="0" via=":102_7_0" dir="R" state="M"/>
    <connection from="130" to="-104" fromLane="1" toLane="0" via=":102_8_0" dir="s" state="M"/>
    <connection from="133" to="-164" fromLane="0" toLane="0" via=":131_6_0" dir="r" state="M"/>
    <connection from="133" to="170" fromLane="0" toLane="0" via=":131_7_0" dir="s" state="M"/>
    <connection from="133" to="-135" fromLane="1" toLane="0" via=":131_8_0" dir="l" state="m"/>
    <connection from="134" to="139" fromLane="0" toLane="0" via=":105_3_0" dir="R" state="m"/>
    <connection from="134" to="136" fromLane="0" toLane="0" via=":105_4_0" dir="s" state="m"/>
    <connection from="134" to="-106" fromLane="0" toLane="1" via=":105_5_0" dir="l" state="m"/>
    <connection from="135" to="-133" fromLane="0" toLane="0" via=":131_9_0" dir="r" state="M"/>
    <connection from="135" to="-164" fromLane="0" toLane="0" via=":131_10_0" dir="s" state="m"/>
    <connection from="135" to="170" fromLane="0" toLane="0" via=":131_11_0" dir="l" state="m"/>
    <connection from="136" to="142" fromLane="0" toLane="0" via=":107_6_0" dir="r" state="M"/>
    <connection from="136" to="141" fromLane="0" toLane="0" via=":107_7_0" dir="s" state="M"/>
    <connection from="136" to="-108" fromLane="0" toLane="0" via=":107_8_0" dir="l" state="m"/>
    <connection from="139" to="178" fromLane="0" toLane="0" via=":137_3_0" dir="s" state="m"/>
    <connection from="139" to="-144" fromLane="0" toLane="0" via=":137_4_0" dir="L" state="m"/>
    <connection from="139" to="-142" fromLane="0" toLane="0" via=":137_5_0" dir="l" state="m"/>
    <connection from="141" to="144" fromLane="0" toLane="0" via=":110_6_0" dir="r" state="m"/>
    <connection from="141" to="146" fromLane="0" toLane="0" via=":110_7_0" dir="R" state="m"/>
    <connection from="141" to="-111" fromLane="0" toLane="0" via=":110_8_0" dir="l" state="m"/>
    <connection from="142" to="-139" fromLane="0" toLane="0" via=":137_6_0" dir="r" state="m"/>
    <connection from="142" to="178" fromLane="0" toLane="0" via=":137_7_0" dir="L" state="m"/>
    <connection from="142" to="-144" fromLane="0" toLane="0" via=":137_8_0" dir="l" state="m"/>
    <connection from="144" to="-142" fromLane="0" toLane="0" via=":137_9_0" dir="r" state="M"/>
    <connection from="144" to="-139" fromLane="0" toLane="0" via=":137_10_0" dir="R" state="M"/>
    <connection from="144" to="178" fromLane="0" toLane="0" via=":137_11_0" dir="l" state="M"/>
    <connection from="146" to="179" fromLane="0" toLane="0" via=":145_10_0" dir="r" state="M"/>
    <connection from="146" to="181" fromLane="0" toLane="0" via=":145_11_0" dir="s" state="m"/>
    <connection from="146" to="184" fromLane="0" toLane="1" via=":145_12_0" dir="l" state="m"/>
    <connection from="147" to="151" fromLane="0" toLane="0" via=":116_6_0" dir="r" state="M"/>
    <connection from="147" to="154" fromLane="0" toLane="0" via=":116_7_0" dir="R" state="m"/>
    <connection from="147" to="-117" fromLane="0" toLane="0" via=":116_8_0" dir="l" state="m"/>
    <connection from="149" to="187" fromLane="0" toLane="0" via=":148_9_0" dir="s" state="m"/>
    <connection from="149" to="186" fromLane="0" toLane="0" via=":148_10_0" dir="L" state="m"/>
    <connection from="149" to="-151" fromLane="0" toLane="1" via=":148_11_0" dir="l" state="m"/>
    <connection from="15" to="24" fromLane="0" toLane="0" via=":13_1_0" dir="r" state="M"/>
    <connection from="15" to="24" fromLane="0" toLane="1" via=":13_1_1" dir="r" state="M"/>
    <connection from="151" to="-149" fromLane="0" toLane="0" via=":148_0_0" dir="r" state="M"/>
    <connection from="151" to="187" fromLane="0" toLane="0" via=":148_1_0" dir="l" state="M"/>
    <connection from="151" to="186" fromLane="1" toLane="0" via=":148_2_0" dir="l" state="M"/>
    <connection from="154" to="-186" fromLane="0" toLane="0" via=":152_4_0" dir="r" state="M"/>
    <connection from="154" to="190" fromLane="0" toLane="0" via=":152_5_0" dir="s" state="m"/>
    <connection from="157" to="192" fromLane="0" toLane="0" via=":155_2_0" dir="s" state="M"/>
    <connection from="157" to="-160" fromLane="0" toLane="0" via=":155_3_0" dir="l" state="="/>
    <connection from="159" to="162" fromLane="0" toLane="0" via=":124_3_0" dir="r" state="M"/>
    <connection from="159" to="-129" fromLane="0" toLane="0" via=":124_4_0" dir="L" state="M"/>
    <connection from="159" to="-126" fromLane="0" toLane="0" via=":124_5_0" dir="l" state="m"/>
    <connection from="160" to="-157" fromLane="0" toLane="0" via=":155_4_0" dir="r" state="M"/>
    <connection from="160" to="192" fromLane="0" toLane="0" via=":155_5_0" dir="l" state="="/>
    <connection from="162" to="-194" fromLane="0" toLane="0" via=":161_9_0" dir="r" state="m"/>
    <connection from="162" to="201" fromLane="0" toLane="0" via=":161_10_0" dir="s" state="m"/>
    <connection from="162" to="200" fromLane="0" toLane="1" via=":161_11_0" dir="l" state="m"/>
    <connection from="164" to="170" fromLane="0" toLane="0" via=":131_3_0" dir="r" state="m"/>
    <connection from="164" to="-135" fromLane="0" toLane="0" via=":131_4_0" dir="s" state="m"/>
    <connection from="164" to="-133" fromLane="0" toLane="1" via=":131_5_0" dir="l" state="m"/>
    <connection from="166" to="-200" fromLane="0" toLane="0" via=":165_9_0" dir="r" state="M"/>
    <connection from="166" to="203" fromLane="0" toLane="0" via=":165_10_0" dir="R" state="m"/>
    <connection from="166" to="205" fromLane="0" toLane="0" via=":165_11_0" dir="s" state="m"/>
    <connection from="168" to="209" fromLane="0" toLane="0" via=":167_6_0" dir="r" state="m"/>
    <connection from="168" to="206" fromLane="0" toLane="0" via=":167_7_0" dir="s" state="m"/>
    <connection from="168" to="-172" fromLane="0" toLane="1" via=":167_8_0" dir="l" state="m"/>
    <connection from="170" to="172" fromLane="0" toLane="0" via=":169_4_0" dir="r" state="M"/>
    <connection from="170" to="175" fromLane="0" toLane="0" via=":169_5_0" dir="R" state="m"/>
    <connection from="172" to="-168" fromLane="0" toLane="0" via=":167_9_0" dir="r" state="M"/>
    <connection from="172" to="209" fromLane="0" toLane="0" via=":167_10_0" dir="L" state="M"/>
    <connection from="172" to="206" fromLane="1" toLane="0" via=":167_11_0" dir="l" state="M"/>
    <connection from="175" to="-206" fromLane="0" toLane="0" via=":173_9_0" dir="r" state="M"/>
    <connection from="175" to="211" fromLane="0" toLane="0" via=":173_10_0" dir="R" state="M"/>
    <connection from="175" to="213" fromLane="0" toLane="1" via=":173_11_0" dir="s" state="M"/>
    <connection from="178" to="215" fromLane="0" toLane="0" via=":176_3_0" dir="s" state="m"/>
    <connection from="178" to="215" fromLane="0" toLane="1" via=":176_3_1" dir="s" state="m"/>
    <connection from="178" to="-179" fromLane="0" toLane="1" via=":176_5_0" dir="l" state="m"/>
    <connection from="179" to="-178" fromLane="0" toLane="0" via=":176_6_0" dir="r" state="M"/>
    <connection from="179" to="215" fromLane="0" toLane="0" via=":176_7_0" dir="l" state="M"/>
    <connection from="179" to="215" fromLane="1" toLane="1" via=":176_7_1" dir="l" state="M"/>
    <connection from="18" to="-54" fromLane="0" toLane="0" via=":16_11_0" dir="s" state="M"/>
    <connection from="18" to="-54" fromLane="1" toLane="1" via=":16_11_1" dir="s" state="M"/>
    <connection from="18" to="60" fromLane="1" toLane="1" via=":16_13_0" dir="L" state="m"/>
    <connection from="18" to="59" fromLane="1" toLane="0" via=":16_14_0" dir="l" state="m"/>
    <connection from="181" to="-215" fromLane="0" toLane="0" via=":180_4_0" dir="r" state="M"/>
    <connection from="181" to="217" fromLane="0" toLane="0" via=":180_5_0" dir="s" state="m"/>
    <connection from="184" to="221" fromLane="0" toLane="0" via=":182_7_0" dir="R" state="M"/>
    <connection from="184" to="218" fromLane="0" toLane="0" via=":182_8_0" dir="s" state="M"/>
    <connection from="184" to="-187" fromLane="1" toLane="0" via=":182_9_0" dir="l" state="M"/>
    <connection from="186" to="190" fromLane="0" toLane="0" via=":152_2_0" dir="r" state="M"/>
    <connection from="186" to="-154" fromLane="0" toLane="0" via=":152_3_0" dir="l" state="M"/>
    <connection from="187" to="-184" fromLane="0" toLane="0" via=":182_10_0" dir="r" state="M"/>
    <connection from="187" to="221" fromLane="0" toLane="0" via=":182_11_0" dir="s" state="m"/>
    <connection from="187" to="218" fromLane="0" toLane="0" via=":182_12_0" dir="l" state="m"/>
    <connection from="190" to="-218" fromLane="0" toLane="0" via=":188_9_0" dir="r" state="M"/>
    <connection from="190" to="222" fromLane="0" toLane="0" via=":188_10_0" dir="R" state="M"/>
    <connection from="190" to="224" fromLane="0" toLane="0" via=":188_11_0" dir="s" state="M"/>
    <connection from="192" to="227" fromLane="0" toLane="0" via=":191_6_0" dir="s" state="M"/>
    <connection from="192" to="225" fromLane="0" toLane="0" via=":191_7_0" dir="L" state="m"/>
    <connection from="192" to="-195" fromLane="0" toLane="0" via=":191_8_0" dir="l" state="m"/>
    <connection from="194" to="201" fromLane="0" toLane="0" via=":161_6_0" dir="r" state="m"/>
    <connection from="194" to="200" fromLane="0" toLane="1" via=":161_7_0" dir="R" state="m"/>
    <connection from="194" to="-162" fromLane="0" toLane="0" via=":161_8_0" dir="l" state="m"/>
    <connection from="195" to="-192" fromLane="0" toLane="0" via=":191_9_0" dir="r" state="m"/>
    <connection from="195" to="227" fromLane="0" toLane="0" via=":191_10_0" dir="L" state="m"/>
    <connection from="195" to="225" fromLane="0" toLane="0" via=":191_11_0" dir="l" state="m"/>
    <connection from="197" to="-225" fromLane="0" toLane="0" via=":196_9_0" dir="r" state="M"/>
    <connection from="197" to="228" fromLane="0" toLane="0" via=":196_10_0" dir="R" state="M"/>
    <connection from="197" to="230" fromLane="0" toLane="0" via=":196_11_0" dir="s" state="M"/>
    <connection from="199" to="231" fromLane="0" toLane="0" via=":198_3_0" dir="s" state="M"/>
    <connection from="199" to="-203" fromLane="0" toLane="0" via=":198_4_0" dir="L" state="m"/>
    <connection from="199" to="-201" fromLane="0" toLane="0" via=":198_5_0" dir="l" state="m"/>
    <connection from="200" to="203" fromLane="0" toLane="0" via=":165_6_0" dir="r" state="M"/>
    <connection from="200" to="205" fromLane="0" toLane="0" via=":165_7_0" dir="R" state="M"/>
    <connection from="200" to="-166" fromLane="1" toLane="0" via=":165_8_0" dir="l" state="M"/>
    <connection from="201" to="-199" fromLane="0" toLane="0" via=":198_6_0" dir="r" state="m"/>
    <connection from="201" to="231" fromLane="0" toLane="0" via=":198_7_0" dir="L" state="m"/>
    <connection from="201" to="-203" fromLane="0" toLane="0" via=":198_8_0" dir="l" state="m"/>
    <connection from="203" to="-201" fromLane="0" toLane="0" via=":198_9_0" dir="r" state="m"/>
    <connection from="203" to="-199" fromLane="0" toLane="0" via=":198_10_0" dir="s" state="m"/>
    <connection from="203" to="231" fromLane="0" toLane="0" via=":198_11_0" dir="l" state="m"/>
    <connection from="205" to="-231" fromLane="0" toLane="0" via=":204_6_0" dir="r" state="m"/>
    <connection from="205" to="235" fromLane="0" toLane="0" via=":204_7_0" dir="R" state="m"/>
    <connection from="205" to="232" fromLane="0" toLane="0" via=":204_8_0" dir="l" state="m"/>
    <connection from="206" to="211" fromLane="0" toLane="0" via=":173_6_0" dir="r" state="m"/>
    <connection from="206" to="213" fromLane="0" toLane="1" via=":173_7_0" dir="R" state="m"/>
    <connection from="206" to="-175" fromLane="0" toLane="0" via=":173_8_0" dir="l" state="m"/>
    <connection from="209" to="-232" fromLane="0" toLane="0" via=":207_6_0" dir="r" state="m"/>
    <connection from="209" to="238" fromLane="0" toLane="0" via=":207_7_0" dir="s" state="m"/>
    <connection from="209" to="-211" fromLane="0" toLane="0" via=":207_8_0" dir="l" state="m"/>
    <connection from="21" to="-59" fromLane="0" toLane="0" via=":19_9_0" dir="r" state="M"/>
    <connection from="21" to="62" fromLane="0" toLane="0" via=":19_10_0" dir="s" state="M"/>
    <connection from="21" to="65" fromLane="0" toLane="1" via=":19_11_0" dir="L" state="M"/>
    <connection from="211" to="-209" fromLane="0" toLane="0" via=":207_9_0" dir="r" state="M"/>
    <connection from="211" to="-232" fromLane="0" toLane="0" via=":207_10_0" dir="s" state="M"/>
    <connection from="211" to="238" fromLane="0" toLane="0" via=":207_11_0" dir="l" state="m"/>
    <connection from="213" to="241" fromLane="0" toLane="0" via=":212_8_0" dir="r" state="M"/>
    <connection from="213" to="243" fromLane="0" toLane="0" via=":212_9_0" dir="s" state="M"/>
    <connection from="213" to="240" fromLane="1" toLane="1" via=":212_10_0" dir="l" state="M"/>
    <connection from="215" to="217" fromLane="0" toLane="0" via=":180_2_0" dir="r" state="M"/>
    <connection from="215" to="-181" fromLane="1" toLane="0" via=":180_3_0" dir="l" state="M"/>
    <connection from="217" to="-240" fromLane="0" toLane="0" via=":216_9_0" dir="s" state="M"/>
    <connection from="217" to="248" fromLane="0" toLane="0" via=":216_10_0" dir="L" state="m"/>
    <connection from="217" to="245" fromLane="0" toLane="0" via=":216_11_0" dir="l" state="m"/>
    <connection from="218" to="222" fromLane="0" toLane="0" via=":188_6_0" dir="r" state="m"/>
    <connection from="218" to="224" fromLane="0" toLane="0" via=":188_7_0" dir="R" state="m"/>
    <connection from="218" to="-190" fromLane="0" toLane="0" via=":188_8_0" dir="l" state="m"/>
    <connection from="221" to="258" fromLane="0" toLane="0" via=":219_6_0" dir="s" state="M"/>
    <connection from="221" to="257" fromLane="0" toLane="0" via=":219_7_0" dir="L" state="m"/>
    <connection from="221" to="-222" fromLane="0" toLane="0" via=":219_8_0" dir="l" state="m"/>
    <connection from="222" to="-221" fromLane="0" toLane="0" via=":219_9_0" dir="r" state="M"/>
    <connection from="222" to="258" fromLane="0" toLane="1" via=":219_10_0" dir="s" state="M"/>
    <connection from="222" to="257" fromLane="0" toLane="0" via=":219_11_0" dir="l" state="m"/>
    <connection from="224" to="-257" fromLane="0" toLane="0" via=":223_4_0" dir="r" state="M"/>
    <connection from="224" to="260" fromLane="0" toLane="0" via=":223_5_0" dir="s" state="M"/>
    <connection from="225" to="228" fromLane="0" toLane="0" via=":196_6_0" dir="r" state="m"/>
    <connection from="225" to="230" fromLane="0" toLane="0" via=":196_7_0" dir="R" state="m"/>
    <connection from="225" to="-197" fromLane="0" toLane="0" via=":196_8_0" dir="l" state="m"/>
    <connection from="227" to="264" fromLane="0" toLane="0" via=":226_6_0" dir="s" state="m"/>
    <connection from="227" to="262" fromLane="0" toLane="0" via=":226_7_0" dir="L" state="m"/>
    <connection from="227" to="-228" fromLane="0" toLane="0" via=":226_8_0" dir="l" state="m"/>
    <connection from="228" to="-227" fromLane="0" toLane="0" via=":226_9_0" dir="r" state="m"/>
    <connection from="228" to="264" fromLane="0" toLane="0" via=":226_10_0" dir="l" state="m"/>
    <connection from="228" to="262" fromLane="0" toLane="0" via=":226_11_0" dir="l" state="m"/>
    <connection from="230" to="-262" fromLane="0" toLane="0" via=":229_4_0" dir="r" state="M"/>
    <connection from="230" to="265" fromLane="0" toLane="0" via=":229_5_0" dir="s" state="="/>
    <connection from="231" to="235" fromLane="0" toLane="0" via=":204_3_0" dir="r" state="m"/>
    <connection from="231" to="232" fromLane="0" toLane="0" via=":204_4_0" dir="s" state="m"/>
    <connection from="231" to="-205" fromLane="0" toLane="0" via=":204_5_0" dir="l" state="m"/>
    <connection from="232" to="238" fromLane="0" toLane="0" via=":207_3_0" dir="r" state="M"/>
    <connection from="232" to="-211" fromLane="0" toLane="0" via=":207_4_0" dir="s" state="M"/>
    <connection from="232" to="-209" fromLane="0" toLane="0" via=":207_5_0" dir="l" state="m"/>
    <connection from="235" to="270" fromLane="0" toLane="0" via=":233_4_0" dir="s" state="M"/>
    <connection from="235" to="268" fromLane="0" toLane="0" via=":233_5_0" dir="l" state="m"/>
    <connection from="238" to="-271" fromLane="0" toLane="0" via=":236_6_0" dir="r" state="m"/>
    <connection from="238" to="277" fromLane="0" toLane="0" via=":236_7_0" dir="L" state="m"/>
    <connection from="238" to="-241" fromLane="0" toLane="0" via=":236_8_0" dir="l" state="m"/>
    <connection from="24" to="69" fromLane="0" toLane="0" via=":22_6_0" dir="r" state="M"/>
    <connection from="24" to="67" fromLane="0" toLane="0" via=":22_7_0" dir="s" state="M"/>
    <connection from="24" to="-28" fromLane="1" toLane="0" via=":22_8_0" dir="l" state="m"/>
    <connection from="240" to="248" fromLane="0" toLane="0" via=":216_6_0" dir="r" state="M"/>
    <connection from="240" to="245" fromLane="0" toLane="0" via=":216_7_0" dir="s" state="M"/>
    <connection from="240" to="-217" fromLane="1" toLane="0" via=":216_8_0" dir="L" state="m"/>
    <connection from="241" to="-238" fromLane="0" toLane="0" via=":236_9_0" dir="r" state="m"/>
    <connection from="241" to="-271" fromLane="0" toLane="0" via=":236_10_0" dir="s" state="m"/>
    <connection from="241" to="277" fromLane="0" toLane="0" via=":236_11_0" dir="l" state="m"/>
    <connection from="243" to="278" fromLane="0" toLane="0" via=":242_9_0" dir="r" state="M"/>
    <connection from="243" to="280" fromLane="0" toLane="0" via=":242_10_0" dir="s" state="m"/>
    <connection from="243" to="282" fromLane="0" toLane="0" via=":242_11_0" dir="l" state="m"/>
    <connection from="245" to="250" fromLane="0" toLane="0" via=":244_9_0" dir="r" state="M"/>
    <connection from="245" to="253" fromLane="0" toLane="0" via=":244_10_0" dir="R" state="="/>
    <connection from="245" to="256" fromLane="0" toLane="0" via=":244_11_0" dir="s" state="="/>
    <connection from="248" to="284" fromLane="0" toLane="0" via=":246_6_0" dir="s" state="M"/>
    <connection from="248" to="283" fromLane="0" toLane="0" via=":246_7_0" dir="L" state="m"/>
    <connection from="248" to="-250" fromLane="0" toLane="0" via=":246_8_0" dir="l" state="m"/>
    <connection from="250" to="-248" fromLane="0" toLane="0" via=":246_9_0" dir="r" state="m"/>
    <connection from="250" to="284" fromLane="0" toLane="0" via=":246_10_0" dir="L" state="m"/>
    <connection from="250" to="283" fromLane="0" toLane="0" via=":246_11_0" dir="l" state="m"/>
    <connection from="253" to="-283" fromLane="0" toLane="0" via=":251_6_0" dir="r" state="M"/>
    <connection from="253" to="288" fromLane="0" toLane="0" via=":251_7_0" dir="L" state="="/>
    <connection from="253" to="285" fromLane="0" toLane="0" via=":251_8_0" dir="l" state="="/>
    <connection from="256" to="-285" fromLane="0" toLane="0" via=":254_7_0" dir="r" state="m"/>
    <connection from="256" to="289" fromLane="0" toLane="1" via=":254_8_0" dir="R" state="m"/>
    <connection from="256" to="-258" fromLane="0" toLane="1" via=":254_9_0" dir="l" state="m"/>
    <connection from="257" to="260" fromLane="0" toLane="0" via=":223_2_0" dir="s" state="m"/>
    <connection from="257" to="-224" fromLane="0" toLane="0" via=":223_3_0" dir="l" state="m"/>
    <connection from="258" to="-256" fromLane="0" toLane="0" via=":254_10_0" dir="r" state="M"/>
    <connection from="258" to="-285" fromLane="0" toLane="0" via=":254_11_0" dir="R" state="M"/>
    <connection from="258" to="289" fromLane="0" toLane="0" via=":254_12_0" dir="s" state="M"/>
    <connection from="258" to="289" fromLane="1" toLane="1" via=":254_12_1" dir="s" state="M"/>
    <connection from="260" to="290" fromLane="0" toLane="0" via=":259_4_0" dir="r" state="M"/>
    <connection from="260" to="292" fromLane="0" toLane="0" via=":259_5_0" dir="s" state="m"/>
    <connection from="262" to="265" fromLane="0" toLane="0" via=":229_2_0" dir="r" state="M"/>
    <connection from="262" to="-230" fromLane="0" toLane="0" via=":229_3_0" dir="l" state="="/>
    <connection from="264" to="298" fromLane="0" toLane="0" via=":263_6_0" dir="s" state="m"/>
    <connection from="264" to="295" fromLane="0" toLane="1" via=":263_7_0" dir="L" state="m"/>
    <connection from="264" to="-265" fromLane="0" toLane="0" via=":263_8_0" dir="l" state="m"/>
    <connection from="265" to="-264" fromLane="0" toLane="0" via=":263_9_0" dir="r" state="m"/>
    <connection from="265" to="298" fromLane="0" toLane="0" via=":263_10_0" dir="s" state="m"/>
    <connection from="265" to="295" fromLane="0" toLane="1" via=":263_11_0" dir="l" state="m"/>
    <connection from="268" to="274" fromLane="0" toLane="0" via=":266_2_0" dir="r" state="M"/>
    <connection from="268" to="271" fromLane="0" toLane="0" via=":266_3_0" dir="l" state="="/>
    <connection from="27" to="35" fromLane="0" toLane="0" via=":26_4_0" dir="r" state="m"/>
    <connection from="27" to="32" fromLane="0" toLane="1" via=":26_5_0" dir="R" state="m"/>
    <connection from="270" to="-299" fromLane="0" toLane="0" via=":269_4_0" dir="R" state="M"/>
    <connection from="270" to="305" fromLane="0" toLane="0" via=":269_5_0" dir="s" state="m"/>
    <connection from="271" to="277" fromLane="0" toLane="0" via=":236_3_0" dir="r" state="M"/>
    <connection from="271" to="-241" fromLane="0" toLane="0" via=":236_4_0" dir="s" state="m"/>
    <connection from="271" to="-238" fromLane="0" toLane="0" via=":236_5_0" dir="l" state="m"/>
    <connection from="274" to="308" fromLane="0" toLane="0" via=":272_6_0" dir="r" state="M"/>
    <connection from="274" to="311" fromLane="0" toLane="0" via=":272_7_0" dir="L" state="="/>
    <connection from="274" to="306" fromLane="0" toLane="0" via=":272_8_0" dir="l" state="="/>
    <connection from="277" to="-306" fromLane="0" toLane="0" via=":275_7_0" dir="r" state="m"/>
    <connection from="277" to="313" fromLane="0" toLane="0" via=":275_8_0" dir="s" state="m"/>
    <connection from="277" to="-278" fromLane="0" toLane="1" via=":275_9_0" dir="l" state="m"/>
    <connection from="278" to="-277" fromLane="0" toLane="0" via=":275_10_0" dir="r" state="M"/>
    <connection from="278" to="-306" fromLane="0" toLane="0" via=":275_11_0" dir="s" state="M"/>
    <connection from="278" to="313" fromLane="1" toLane="0" via=":275_12_0" dir="l" state="M"/>
    <connection from="28" to="-24" fromLane="0" toLane="0" via=":22_9_0" dir="r" state="M"/>
    <connection from="28" to="69" fromLane="0" toLane="0" via=":22_10_0" dir="L" state="m"/>
    <connection from="28" to="67" fromLane="0" toLane="0" via=":22_11_0" dir="l" state="m"/>
    <connection from="280" to="-313" fromLane="0" toLane="0" via=":279_9_0" dir="r" state="m"/>
    <connection from="280" to="314" fromLane="0" toLane="0" via=":279_10_0" dir="R" state="m"/>
    <connection from="280" to="317" fromLane="0" toLane="0" via=":279_11_0" dir="s" state="m"/>
    <connection from="282" to="321" fromLane="0" toLane="0" via=":281_6_0" dir="r" state="M"/>
    <connection from="282" to="319" fromLane="0" toLane="0" via=":281_7_0" dir="s" state="M"/>
    <connection from="282" to="-284" fromLane="0" toLane="0" via=":281_8_0" dir="l" state="M"/>
    <connection from="283" to="288" fromLane="0" toLane="0" via=":251_3_0" dir="s" state="M"/>
    <connection from="283" to="285" fromLane="0" toLane="0" via=":251_4_0" dir="L" state="="/>
    <connection from="283" to="-253" fromLane="0" toLane="0" via=":251_5_0" dir="l" state="="/>
    <connection from="284" to="-282" fromLane="0" toLane="0" via=":281_9_0" dir="r" state="M"/>
    <connection from="284" to="321" fromLane="0" toLane="0" via=":281_10_0" dir="s" state="m"/>
    <connection from="284" to="319" fromLane="0" toLane="0" via=":281_11_0" dir="l" state="m"/>
    <connection from="285" to="289" fromLane="0" toLane="0" via=":254_4_0" dir="r" state="m"/>
    <connection from="285" to="-258" fromLane="0" toLane="1" via=":254_5_0" dir="s" state="m"/>
    <connection from="285" to="-256" fromLane="0" toLane="0" via=":254_6_0" dir="l" state="m"/>
    <connection from="288" to="-290" fromLane="0" toLane="0" via=":286_0_0" dir="s" state="m"/>
    <connection from="288" to="-289" fromLane="0" toLane="1" via=":286_1_0" dir="l" state="m"/>
    <connection from="289" to="-288" fromLane="0" toLane="0" via=":286_2_0" dir="r" state="M"/>
    <connection from="289" to="-290" fromLane="1" toLane="0" via=":286_3_0" dir="l" state="M"/>
    <connection from="290" to="-289" fromLane="0" toLane="0" via=":286_4_0" dir="r" state="M"/>
    <connection from="290" to="-288" fromLane="0" toLane="0" via=":286_5_0" dir="s" state="m"/>
    <connection from="292" to="328" fromLane="0" toLane="0" via=":291_4_0" dir="r" state="M"/>
    <connection from="292" to="331" fromLane="0" toLane="0" via=":291_5_0" dir="s" state="m"/>
    <connection from="295" to="301" fromLane="0" toLane="0" via=":293_6_0" dir="R" state="M"/>
    <connection from="295" to="304" fromLane="0" toLane="0" via=":293_7_0" dir="s" state="m"/>
    <connection from="295" to="299" fromLane="1" toLane="0" via=":293_8_0" dir="l" state="m"/>
    <connection from="298" to="333" fromLane="0" toLane="0" via=":296_0_0" dir="l" state="M"/>
    <connection from="299" to="305" fromLane="0" toLane="0" via=":269_2_0" dir="r" state="M"/>
    <connection from="299" to="-270" fromLane="0" toLane="0" via=":269_3_0" dir="s" state="M"/>
    <connection from="3" to="10" fromLane="0" toLane="0" via=":2_2_0" dir="r" state="M"/>
    <connection from="3" to="7" fromLane="0" toLane="0" via=":2_3_0" dir="l" state="M"/>
    <connection from="30" to="-67" fromLane="0" toLane="0" via=":29_9_0" dir="r" state="M"/>
    <connection from="30" to="70" fromLane="0" toLane="0" via=":29_10_0" dir="R" state="M"/>
    <connection from="30" to="72" fromLane="1" toLane="0" via=":29_11_0" dir="s" state="M"/>
    <connection from="301" to="-333" fromLane="0" toLane="0" via=":300_2_0" dir="r" state="m"/>
    <connection from="301" to="334" fromLane="0" toLane="1" via=":300_3_0" dir="l" state="m"/>
    <connection from="304" to="-334" fromLane="0" toLane="0" via=":302_3_0" dir="r" state="M"/>
    <connection from="304" to="-308" fromLane="0" toLane="0" via=":302_4_0" dir="s" state="m"/>
    <connection from="304" to="-305" fromLane="0" toLane="0" via=":302_5_0" dir="l" state="m"/>
    <connection from="305" to="-304" fromLane="0" toLane="0" via=":302_6_0" dir="r" state="m"/>
    <connection from="305" to="-334" fromLane="0" toLane="1" via=":302_7_0" dir="R" state="m"/>
    <connection from="305" to="-308" fromLane="0" toLane="0" via=":302_8_0" dir="l" state="m"/>
    <connection from="306" to="313" fromLane="0" toLane="0" via=":275_3_0" dir="r" state="m"/>
    <connection from="306" to="-278" fromLane="0" toLane="0" via=":275_4_0" dir="s" state="m"/>
    <connection from="306" to="-278" fromLane="0" toLane="1" via=":275_4_1" dir="s" state="m"/>
    <connection from="306" to="-277" fromLane="0" toLane="0" via=":275_6_0" dir="l" state="m"/>
    <connection from="308" to="-305" fromLane="0" toLane="0" via=":302_9_0" dir="r" state="M"/>
    <connection from="308" to="-304" fromLane="0" toLane="0" via=":302_10_0" dir="R" state="M"/>
    <connection from="308" to="-334" fromLane="0" toLane="1" via=":302_11_0" dir="s" state="M"/>
    <connection from="311" to="-337" fromLane="0" toLane="0" via=":309_6_0" dir="r" state="M"/>
    <connection from="311" to="338" fromLane="0" toLane="0" via=":309_7_0" dir="s" state="M"/>
    <connection from="311" to="-314" fromLane="0" toLane="0" via=":309_8_0" dir="l" state="m"/>
    <connection from="313" to="314" fromLane="0" toLane="0" via=":279_6_0" dir="r" state="M"/>
    <connection from="313" to="317" fromLane="0" toLane="0" via=":279_7_0" dir="s" state="M"/>
    <connection from="313" to="-280" fromLane="0" toLane="0" via=":279_8_0" dir="l" state="m"/>
    <connection from="314" to="-311" fromLane="0" toLane="0" via=":309_9_0" dir="r" state="m"/>
    <connection from="314" to="-337" fromLane="0" toLane="0" via=":309_10_0" dir="s" state="m"/>
    <connection from="314" to="338" fromLane="0" toLane="0" via=":309_11_0" dir="l" state="m"/>
    <connection from="317" to="-338" fromLane="0" toLane="0" via=":315_2_0" dir="r" state="M"/>
    <connection from="317" to="340" fromLane="0" toLane="0" via=":315_3_0" dir="l" state="="/>
    <connection from="319" to="322" fromLane="0" toLane="0" via=":318_9_0" dir="r" state="m"/>
    <connection from="319" to="324" fromLane="0" toLane="1" via=":318_10_0" dir="R" state="m"/>
    <connection from="319" to="327" fromLane="0" toLane="0" via=":318_11_0" dir="s" state="m"/>
    <connection from="32" to="39" fromLane="0" toLane="0" via=":31_7_0" dir="r" state="M"/>
    <connection from="32" to="41" fromLane="0" toLane="0" via=":31_8_0" dir="s" state="M"/>
    <connection from="32" to="41" fromLane="1" toLane="1" via=":31_8_1" dir="s" state="M"/>
    <connection from="32" to="37" fromLane="1" toLane="0" via=":31_10_0" dir="l" state="m"/>
    <connection from="321" to="-340" fromLane="0" toLane="0" via=":320_6_0" dir="r" state="m"/>
    <connection from="321" to="342" fromLane="0" toLane="0" via=":320_7_0" dir="L" state="m"/>
    <connection from="321" to="-322" fromLane="0" toLane="0" via=":320_8_0" dir="l" state="m"/>
    <connection from="322" to="-321" fromLane="0" toLane="0" via=":320_9_0" dir="r" state="M"/>
    <connection from="322" to="-340" fromLane="0" toLane="0" via=":320_10_0" dir="s" state="M"/>
    <connection from="322" to="342" fromLane="0" toLane="0" via=":320_11_0" dir="l" state="M"/>
    <connection from="324" to="-342" fromLane="0" toLane="0" via=":323_2_0" dir="r" state="M"/>
    <connection from="324" to="343" fromLane="1" toLane="0" via=":323_3_0" dir="l" state="M"/>
    <connection from="327" to="-343" fromLane="0" toLane="0" via=":325_6_0" dir="r" state="m"/>
    <connection from="327" to="345" fromLane="0" toLane="0" via=":325_7_0" dir="s" state="m"/>
    <connection from="327" to="-328" fromLane="0" toLane="0" via=":325_8_0" dir="L" state="m"/>
    <connection from="328" to="-327" fromLane="0" toLane="0" via=":325_9_0" dir="R" state="M"/>
    <connection from="328" to="-343" fromLane="0" toLane="0" via=":325_10_0" dir="s" state="M"/>
    <connection from="328" to="345" fromLane="0" toLane="0" via=":325_11_0" dir="l" state="m"/>
    <connection from="331" to="-345" fromLane="0" toLane="0" via=":329_1_0" dir="r" state="M"/>
    <connection from="333" to="334" fromLane="0" toLane="0" via=":300_0_0" dir="L" state="M"/>
    <connection from="333" to="-301" fromLane="0" toLane="0" via=":300_1_0" dir="l" state="m"/>
    <connection from="334" to="-308" fromLane="0" toLane="0" via=":302_0_0" dir="s" state="M"/>
    <connection from="334" to="-305" fromLane="1" toLane="0" via=":302_1_0" dir="L" state="m"/>
    <connection from="334" to="-304" fromLane="1" toLane="0" via=":302_2_0" dir="l" state="m"/>
    <connection from="337" to="338" fromLane="0" toLane="0" via=":309_3_0" dir="R" state="m"/>
    <connection from="337" to="-314" fromLane="0" toLane="0" via=":309_4_0" dir="s" state="m"/>
    <connection from="337" to="-311" fromLane="0" toLane="0" via=":309_5_0" dir="l" state="m"/>
    <connection from="338" to="340" fromLane="0" toLane="0" via=":315_0_0" dir="L" state="M"/>
    <connection from="338" to="-317" fromLane="0" toLane="0" via=":315_1_0" dir="l" state="="/>
    <connection from="340" to="342" fromLane="0" toLane="0" via=":320_3_0" dir="R" state="m"/>
    <connection from="340" to="-322" fromLane="0" toLane="0" via=":320_4_0" dir="s" state="m"/>
    <connection from="340" to="-321" fromLane="0" toLane="0" via=":320_5_0" dir="l" state="m"/>
    <connection from="342" to="343" fromLane="0" toLane="0" via=":323_0_0" dir="L" state="m"/>
    <connection from="342" to="-324" fromLane="0" toLane="1" via=":323_1_0" dir="l" state="m"/>
    <connection from="343" to="345" fromLane="0" toLane="0" via=":325_3_0" dir="R" state="M"/>
    <connection from="343" to="-328" fromLane="0" toLane="0" via=":325_4_0" dir="s" state="M"/>
    <connection from="343" to="-327" fromLane="0" toLane="0" via=":325_5_0" dir="l" state="m"/>
    <connection from="345" to="-331" fromLane="0" toLane="0" via=":329_0_0" dir="l" state="M"/>
    <connection from="35" to="75" fromLane="0" toLane="0" via=":33_2_0" dir="s" state="M"/>
    <connection from="35" to="-39" fromLane="0" toLane="0" via=":33_3_0" dir="l" state="m"/>
    <connection from="37" to="46" fromLane="0" toLane="0" via=":36_4_0" dir="r" state="M"/>
    <connection from="37" to="44" fromLane="0" toLane="0" via=":36_5_0" dir="R" state="="/>
    <connection from="39" to="-35" fromLane="0" toLane="0" via=":33_4_0" dir="r" state="m"/>
    <connection from="39" to="75" fromLane="0" toLane="0" via=":33_5_0" dir="l" state="m"/>
    <connection from="41" to="84" fromLane="0" toLane="0" via=":40_3_0" dir="R" state="M"/>
    <connection from="41" to="-48" fromLane="1" toLane="0" via=":40_4_0" dir="s" state="m"/>
    <connection from="41" to="-46" fromLane="1" toLane="0" via=":40_5_0" dir="l" state="m"/>
    <connection from="44" to="48" fromLane="0" toLane="0" via=":42_4_0" dir="r" state="M"/>
    <connection from="44" to="51" fromLane="0" toLane="0" via=":42_5_0" dir="R" state="M"/>
    <connection from="46" to="-41" fromLane="0" toLane="0" via=":40_6_0" dir="r" state="m"/>
    <connection from="46" to="84" fromLane="0" toLane="0" via=":40_7_0" dir="s" state="m"/>
    <connection from="46" to="84" fromLane="0" toLane="1" via=":40_7_1" dir="s" state="m"/>
    <connection from="46" to="-48" fromLane="0" toLane="0" via=":40_9_0" dir="l" state="m"/>
    <connection from="48" to="-46" fromLane="0" toLane="0" via=":40_10_0" dir="r" state="m"/>
    <connection from="48" to="-41" fromLane="0" toLane="0" via=":40_11_0" dir="s" state="m"/>
    <connection from="48" to="-41" fromLane="0" toLane="1" via=":40_11_1" dir="s" state="m"/>
    <connection from="48" to="84" fromLane="0" toLane="1" via=":40_13_0" dir="l" state="m"/>
    <connection from="5" to="53" fromLane="0" toLane="0" via=":4_1_0" dir="s" state="M"/>
    <connection from="5" to="53" fromLane="0" toLane="1" via=":4_1_1" dir="s" state="M"/>
    <connection from="51" to="-84" fromLane="0" toLane="0" via=":49_9_0" dir="r" state="M"/>
    <connection from="51" to="85" fromLane="0" toLane="0" via=":49_10_0" dir="R" state="m"/>
    <connection from="51" to="88" fromLane="0" toLane="0" via=":49_11_0" dir="s" state="m"/>
    <connection from="53" to="91" fromLane="0" toLane="0" via=":52_6_0" dir="r" state="M"/>
    <connection from="53" to="91" fromLane="1" toLane="1" via=":52_6_1" dir="r" state="M"/>
    <connection from="53" to="89" fromLane="1" toLane="0" via=":52_8_0" dir="s" state="m"/>
    <connection from="54" to="60" fromLane="0" toLane="0" via=":16_7_0" dir="r" state="M"/>
    <connection from="54" to="59" fromLane="0" toLane="0" via=":16_8_0" dir="R" state="M"/>
    <connection from="54" to="-18" fromLane="0" toLane="0" via=":16_9_0" dir="s" state="M"/>
    <connection from="54" to="-18" fromLane="1" toLane="1" via=":16_9_1" dir="s" state="M"/>
    <connection from="56" to="-89" fromLane="0" toLane="0" via=":55_10_0" dir="r" state="M"/>
    <connection from="56" to="92" fromLane="0" toLane="0" via=":55_11_0" dir="R" state="M"/>
    <connection from="56" to="94" fromLane="0" toLane="0" via=":55_12_0" dir="s" state="M"/>
    <connection from="56" to="94" fromLane="1" toLane="1" via=":55_12_1" dir="s" state="M"/>
    <connection from="58" to="97" fromLane="0" toLane="0" via=":57_4_0" dir="s" state="M"/>
    <connection from="58" to="-62" fromLane="0" toLane="0" via=":57_5_0" dir="L" state="M"/>
    <connection from="58" to="-60" fromLane="1" toLane="1" via=":57_6_0" dir="l" state="M"/>
    <connection from="59" to="62" fromLane="0" toLane="0" via=":19_6_0" dir="r" state="m"/>
    <connection from="59" to="65" fromLane="0" toLane="1" via=":19_7_0" dir="R" state="m"/>
    <connection from="59" to="-21" fromLane="0" toLane="0" via=":19_8_0" dir="l" state="m"/>
    <connection from="60" to="-58" fromLane="0" toLane="0" via=":57_7_0" dir="r" state="M"/>
    <connection from="60" to="97" fromLane="1" toLane="0" via=":57_8_0" dir="s" state="m"/>
    <connection from="60" to="-62" fromLane="1" toLane="0" via=":57_9_0" dir="l" state="m"/>
    <connection from="62" to="-60" fromLane="0" toLane="0" via=":57_10_0" dir="r" state="M"/>
    <connection from="62" to="-58" fromLane="0" toLane="1" via=":57_11_0" dir="R" state="m"/>
    <connection from="62" to="97" fromLane="0" toLane="0" via=":57_12_0" dir="l" state="m"/>
    <connection from="65" to="101" fromLane="0" toLane="0" via=":63_3_0" dir="s" state="M"/>
    <connection from="65" to="101" fromLane="1" toLane="1" via=":63_3_1" dir="s" state="M"/>
    <connection from="65" to="99" fromLane="1" toLane="0" via=":63_5_0" dir="l" state="m"/>
    <connection from="67" to="70" fromLane="0" toLane="0" via=":29_6_0" dir="r" state="m"/>
    <connection from="67" to="72" fromLane="0" toLane="0" via=":29_7_0" dir="s" state="m"/>
    <connection from="67" to="-30" fromLane="0" toLane="1" via=":29_8_0" dir="l" state="m"/>
    <connection from="69" to="-99" fromLane="0" toLane="0" via=":68_2_0" dir="r" state="M"/>
    <connection from="69" to="-70" fromLane="0" toLane="0" via=":68_3_0" dir="l" state="="/>
    <connection from="7" to="12" fromLane="0" toLane="0" via=":6_1_0" dir="r" state="M"/>
    <connection from="70" to="-69" fromLane="0" toLane="0" via=":68_4_0" dir="r" state="M"/>
    <connection from="70" to="-99" fromLane="0" toLane="0" via=":68_5_0" dir="s" state="="/>
    <connection from="72" to="104" fromLane="0" toLane="0" via=":71_9_0" dir="r" state="M"/>
    <connection from="72" to="106" fromLane="0" toLane="1" via=":71_10_0" dir="s" state="M"/>
    <connection from="72" to="108" fromLane="0" toLane="0" via=":71_11_0" dir="L" state="m"/>
    <connection from="75" to="109" fromLane="0" toLane="0" via=":73_2_0" dir="L" state="M"/>
    <connection from="75" to="-77" fromLane="0" toLane="1" via=":73_3_0" dir="l" state="="/>
    <connection from="77" to="-75" fromLane="0" toLane="0" via=":73_4_0" dir="r" state="M"/>
    <connection from="77" to="109" fromLane="1" toLane="1" via=":73_5_0" dir="l" state="="/>
    <connection from="80" to="-109" fromLane="0" toLane="0" via=":78_4_0" dir="r" state="M"/>
    <connection from="80" to="111" fromLane="0" toLane="0" via=":78_5_0" dir="s" state="m"/>
    <connection from="82" to="114" fromLane="0" toLane="0" via=":81_6_0" dir="r" state="M"/>
    <connection from="82" to="112" fromLane="0" toLane="0" via=":81_7_0" dir="s" state="M"/>
    <connection from="82" to="-85" fromLane="1" toLane="0" via=":81_8_0" dir="l" state="m"/>
    <connection from="84" to="85" fromLane="0" toLane="0" via=":49_6_0" dir="r" state="M"/>
    <connection from="84" to="88" fromLane="0" toLane="0" via=":49_7_0" dir="s" state="M"/>
    <connection from="84" to="-51" fromLane="1" toLane="0" via=":49_8_0" dir="l" state="M"/>
    <connection from="85" to="-82" fromLane="0" toLane="0" via=":81_9_0" dir="r" state="M"/>
    <connection from="85" to="114" fromLane="0" toLane="0" via=":81_10_0" dir="s" state="m"/>
    <connection from="85" to="112" fromLane="0" toLane="0" via=":81_11_0" dir="l" state="m"/>
    <connection from="88" to="-112" fromLane="0" toLane="0" via=":86_9_0" dir="r" state="m"/>
    <connection from="88" to="115" fromLane="0" toLane="1" via=":86_10_0" dir="R" state="m"/>
    <connection from="88" to="117" fromLane="0" toLane="0" via=":86_11_0" dir="s" state="m"/>
    <connection from="89" to="92" fromLane="0" toLane="0" via=":55_7_0" dir="r" state="m"/>
    <connection from="89" to="94" fromLane="0" toLane="1" via=":55_8_0" dir="s" state="m"/>
    <connection from="89" to="-56" fromLane="0" toLane="1" via=":55_9_0" dir="l" state="m"/>
    <connection from="91" to="120" fromLane="0" toLane="0" via=":90_2_0" dir="s" state="M"/>
    <connection from="91" to="-92" fromLane="1" toLane="0" via=":90_3_0" dir="l" state="m"/>
    <connection from="92" to="-91" fromLane="0" toLane="0" via=":90_4_0" dir="r" state="M"/>
    <connection from="92" to="120" fromLane="0" toLane="0" via=":90_5_0" dir="l" state="m"/>
    <connection from="94" to="123" fromLane="0" toLane="0" via=":93_6_0" dir="s" state="M"/>
    <connection from="94" to="126" fromLane="1" toLane="0" via=":93_7_0" dir="L" state="m"/>
    <connection from="94" to="121" fromLane="1" toLane="0" via=":93_8_0" dir="l" state="m"/>
    <connection from="97" to="-121" fromLane="0" toLane="0" via=":95_6_0" dir="R" state="m"/>
    <connection from="97" to="129" fromLane="0" toLane="0" via=":95_7_0" dir="s" state="m"/>
    <connection from="97" to="128" fromLane="0" toLane="1" via=":95_8_0" dir="l" state="m"/>
    <connection from="99" to="-70" fromLane="0" toLane="0" via=":68_0_0" dir="s" state="M"/>
    <connection from="99" to="-69" fromLane="0" toLane="0" via=":68_1_0" dir="l" state="="/>

    <connection from=":1_0" to="5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1_1" to="3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":100_0" to="130" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":100_1" to="-101" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":100_2" to="-128" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":100_2" to="-128" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":100_4" to="133" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":100_5" to="130" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":100_5" to="130" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":100_7" to="-101" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":100_8" to="-128" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":100_9" to="133" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":100_9" to="133" fromLane="1" toLane="1" dir="L" state="M"/>
    <connection from=":100_11" to="130" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":100_12" to="-101" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":100_13" to="-128" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":100_13" to="-128" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":100_15" to="133" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":102_0" to="-104" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":102_1" to="-130" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":102_2" to="135" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":102_3" to="134" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":102_4" to="-104" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":102_5" to="-130" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":102_6" to="135" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":102_7" to="134" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":102_8" to="-104" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":102_9" to="-130" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":102_10" to="135" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":102_11" to="134" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":105_0" to="136" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":105_1" to="-106" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":105_2" to="-134" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":105_3" to="139" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":105_4" to="136" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":105_5" to="-106" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":105_6" to="-134" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":105_7" to="139" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":105_8" to="136" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":105_9" to="-106" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":105_10" to="-134" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":105_11" to="139" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":107_0" to="-108" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":107_1" to="-136" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":107_2" to="142" fromLane="0" toLane="0" via=":107_12_0" dir="l" state="m"/>
    <connection from=":107_12" to="142" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":107_3" to="141" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":107_4" to="-108" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":107_5" to="-136" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":107_6" to="142" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":107_7" to="141" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":107_8" to="-108" fromLane="0" toLane="0" via=":107_13_0" dir="l" state="m"/>
    <connection from=":107_13" to="-108" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":107_9" to="-136" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":107_10" to="142" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":107_11" to="141" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":11_0" to="15" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":11_1" to="-12" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":11_2" to="18" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":11_3" to="21" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":11_4" to="15" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":11_5" to="-12" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":11_6" to="18" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":11_7" to="21" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":11_8" to="15" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":11_9" to="-12" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":11_10" to="18" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":11_10" to="18" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":11_12" to="21" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":110_0" to="-111" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":110_1" to="-141" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":110_2" to="144" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":110_3" to="146" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":110_4" to="-111" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":110_5" to="-141" fromLane="0" toLane="0" via=":110_12_0" dir="l" state="m"/>
    <connection from=":110_12" to="-141" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":110_6" to="144" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":110_7" to="146" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":110_8" to="-111" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":110_9" to="-141" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":110_10" to="144" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":110_11" to="146" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":113_0" to="-115" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":113_1" to="-114" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":113_2" to="149" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":113_3" to="147" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":113_4" to="-115" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":113_5" to="-114" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":113_6" to="149" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":113_7" to="147" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":113_8" to="-115" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":113_9" to="-114" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":113_10" to="149" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":113_11" to="147" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":116_0" to="-117" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":116_1" to="-147" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":116_2" to="151" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":116_3" to="154" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":116_4" to="-117" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":116_5" to="-147" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":116_6" to="151" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":116_7" to="154" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":116_8" to="-117" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":116_9" to="-147" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":116_10" to="151" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":116_11" to="154" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":118_0" to="-120" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":118_1" to="157" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":122_0" to="159" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":122_1" to="-123" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":122_2" to="160" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":122_3" to="159" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":122_4" to="-123" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":122_5" to="160" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":124_0" to="-129" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":124_1" to="-126" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":124_2" to="-159" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":124_3" to="162" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":124_4" to="-129" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":124_5" to="-126" fromLane="0" toLane="0" via=":124_12_0" dir="l" state="m"/>
    <connection from=":124_12" to="-126" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":124_6" to="-159" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":124_7" to="162" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":124_8" to="-129" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":124_9" to="-126" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":124_10" to="-159" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":124_11" to="162" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":13_0" to="-15" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":13_1" to="24" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":13_1" to="24" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":131_0" to="-135" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":131_1" to="-133" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":131_2" to="-164" fromLane="0" toLane="0" via=":131_12_0" dir="l" state="m"/>
    <connection from=":131_12" to="-164" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":131_3" to="170" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":131_4" to="-135" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":131_5" to="-133" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":131_6" to="-164" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":131_7" to="170" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":131_8" to="-135" fromLane="0" toLane="0" via=":131_13_0" dir="l" state="m"/>
    <connection from=":131_13" to="-135" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":131_9" to="-133" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":131_10" to="-164" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":131_11" to="170" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":137_0" to="-144" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":137_1" to="-142" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":137_2" to="-139" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":137_3" to="178" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":137_4" to="-144" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":137_5" to="-142" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":137_6" to="-139" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":137_7" to="178" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":137_8" to="-144" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":137_9" to="-142" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":137_10" to="-139" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":137_11" to="178" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":145_0" to="-146" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":145_1" to="179" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":145_2" to="181" fromLane="0" toLane="0" via=":145_13_0" dir="l" state="m"/>
    <connection from=":145_13" to="181" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":145_3" to="184" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":145_4" to="-146" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":145_5" to="179" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":145_6" to="181" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":145_7" to="184" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":145_7" to="184" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":145_9" to="-146" fromLane="0" toLane="0" via=":145_14_0" dir="l" state="m"/>
    <connection from=":145_14" to="-146" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":145_10" to="179" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":145_11" to="181" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":145_12" to="184" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":148_0" to="-149" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":148_1" to="187" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":148_2" to="186" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":148_3" to="-151" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":148_4" to="-149" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":148_5" to="187" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":148_6" to="186" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":148_7" to="-151" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":148_8" to="-149" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":148_9" to="187" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":148_10" to="186" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":148_11" to="-151" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":152_0" to="-154" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":152_1" to="-186" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":152_2" to="190" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":152_3" to="-154" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":152_4" to="-186" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":152_5" to="190" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":155_0" to="-160" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":155_1" to="-157" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":155_2" to="192" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":155_3" to="-160" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":155_4" to="-157" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":155_5" to="192" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":16_0" to="-18" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":16_1" to="-54" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":16_2" to="60" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":16_3" to="59" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":16_4" to="-18" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":16_4" to="-18" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":16_6" to="-54" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":16_7" to="60" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":16_8" to="59" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":16_9" to="-18" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":16_9" to="-18" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":16_11" to="-54" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":16_11" to="-54" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":16_13" to="60" fromLane="0" toLane="1" via=":16_15_0" dir="L" state="m"/>
    <connection from=":16_15" to="60" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":16_14" to="59" fromLane="0" toLane="0" via=":16_16_0" dir="l" state="m"/>
    <connection from=":16_16" to="59" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":161_0" to="-162" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":161_1" to="-194" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":161_2" to="201" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":161_3" to="200" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":161_4" to="-162" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":161_5" to="-194" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":161_6" to="201" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":161_7" to="200" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":161_8" to="-162" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":161_9" to="-194" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":161_10" to="201" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":161_11" to="200" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":163_0" to="164" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":163_1" to="166" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":163_2" to="168" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":163_3" to="164" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":163_4" to="166" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":163_5" to="168" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":165_0" to="-166" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":165_1" to="-200" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":165_2" to="203" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":165_3" to="205" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":165_4" to="-166" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":165_5" to="-200" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":165_6" to="203" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":165_7" to="205" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":165_8" to="-166" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":165_9" to="-200" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":165_10" to="203" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":165_11" to="205" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":167_0" to="-172" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":167_1" to="-168" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":167_2" to="209" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":167_3" to="206" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":167_4" to="-172" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":167_5" to="-168" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":167_6" to="209" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":167_7" to="206" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":167_8" to="-172" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":167_9" to="-168" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":167_10" to="209" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":167_11" to="206" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":169_0" to="-170" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":169_1" to="172" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":169_2" to="175" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":169_3" to="-170" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":169_4" to="172" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":169_5" to="175" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":173_0" to="-175" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":173_1" to="-206" fromLane="0" toLane="0" via=":173_12_0" dir="L" state="m"/>
    <connection from=":173_12" to="-206" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":173_2" to="211" fromLane="0" toLane="0" via=":173_13_0" dir="l" state="m"/>
    <connection from=":173_13" to="211" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":173_3" to="213" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":173_4" to="-175" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":173_5" to="-206" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":173_6" to="211" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":173_7" to="213" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":173_8" to="-175" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":173_9" to="-206" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":173_10" to="211" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":173_11" to="213" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":176_0" to="-179" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":176_0" to="-179" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":176_2" to="-178" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":176_3" to="215" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":176_3" to="215" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":176_5" to="-179" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":176_6" to="-178" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":176_7" to="215" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":176_7" to="215" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":180_0" to="-181" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":180_1" to="-215" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":180_2" to="217" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":180_3" to="-181" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":180_4" to="-215" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":180_5" to="217" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":182_0" to="-187" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":182_1" to="-184" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":182_1" to="-184" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":182_3" to="221" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":182_4" to="218" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":182_5" to="-187" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":182_6" to="-184" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":182_7" to="221" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":182_8" to="218" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":182_9" to="-187" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":182_10" to="-184" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":182_11" to="221" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":182_12" to="218" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":188_0" to="-190" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":188_1" to="-218" fromLane="0" toLane="0" via=":188_12_0" dir="L" state="m"/>
    <connection from=":188_12" to="-218" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":188_2" to="222" fromLane="0" toLane="0" via=":188_13_0" dir="l" state="m"/>
    <connection from=":188_13" to="222" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":188_3" to="224" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":188_4" to="-190" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":188_5" to="-218" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":188_6" to="222" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":188_7" to="224" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":188_8" to="-190" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":188_9" to="-218" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":188_10" to="222" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":188_11" to="224" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":19_0" to="-21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":19_1" to="-59" fromLane="0" toLane="0" via=":19_12_0" dir="L" state="m"/>
    <connection from=":19_12" to="-59" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":19_2" to="62" fromLane="0" toLane="0" via=":19_13_0" dir="l" state="m"/>
    <connection from=":19_13" to="62" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":19_3" to="65" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":19_4" to="-21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":19_5" to="-59" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":19_6" to="62" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":19_7" to="65" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":19_8" to="-21" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":19_9" to="-59" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":19_10" to="62" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":19_11" to="65" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":191_0" to="-195" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":191_1" to="-192" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":191_2" to="227" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":191_3" to="225" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":191_4" to="-195" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":191_5" to="-192" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":191_6" to="227" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":191_7" to="225" fromLane="0" toLane="0" via=":191_12_0" dir="L" state="m"/>
    <connection from=":191_12" to="225" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":191_8" to="-195" fromLane="0" toLane="0" via=":191_13_0" dir="l" state="m"/>
    <connection from=":191_13" to="-195" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":191_9" to="-192" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":191_10" to="227" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":191_11" to="225" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":193_0" to="194" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":193_1" to="195" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":193_2" to="197" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":193_3" to="199" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":193_4" to="194" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":193_5" to="195" fromLane="0" toLane="0" via=":193_12_0" dir="l" state="m"/>
    <connection from=":193_12" to="195" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":193_6" to="197" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":193_7" to="199" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":193_8" to="194" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":193_9" to="195" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":193_10" to="197" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":193_11" to="199" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":196_0" to="-197" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":196_1" to="-225" fromLane="0" toLane="0" via=":196_12_0" dir="L" state="m"/>
    <connection from=":196_12" to="-225" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":196_2" to="228" fromLane="0" toLane="0" via=":196_13_0" dir="l" state="m"/>
    <connection from=":196_13" to="228" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":196_3" to="230" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":196_4" to="-197" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":196_5" to="-225" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":196_6" to="228" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":196_7" to="230" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":196_8" to="-197" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":196_9" to="-225" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":196_10" to="228" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":196_11" to="230" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":198_0" to="-203" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":198_1" to="-201" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":198_2" to="-199" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":198_3" to="231" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":198_4" to="-203" fromLane="0" toLane="0" via=":198_12_0" dir="L" state="m"/>
    <connection from=":198_12" to="-203" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":198_5" to="-201" fromLane="0" toLane="0" via=":198_13_0" dir="l" state="m"/>
    <connection from=":198_13" to="-201" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":198_6" to="-199" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":198_7" to="231" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":198_8" to="-203" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":198_9" to="-201" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":198_10" to="-199" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":198_11" to="231" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":2_0" to="7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":2_1" to="-3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":2_2" to="10" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":2_3" to="7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":2_4" to="-3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":2_5" to="10" fromLane="0" toLane="0" via=":2_6_0" dir="l" state="m"/>
    <connection from=":2_6" to="10" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":204_0" to="232" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":204_1" to="-205" fromLane="0" toLane="0" via=":204_12_0" dir="L" state="m"/>
    <connection from=":204_12" to="-205" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":204_2" to="-231" fromLane="0" toLane="0" via=":204_13_0" dir="l" state="m"/>
    <connection from=":204_13" to="-231" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":204_3" to="235" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":204_4" to="232" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":204_5" to="-205" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":204_6" to="-231" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":204_7" to="235" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":204_8" to="232" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":204_9" to="-205" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":204_10" to="-231" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":204_11" to="235" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":207_0" to="-211" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":207_1" to="-209" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":207_2" to="-232" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":207_3" to="238" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":207_4" to="-211" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":207_5" to="-209" fromLane="0" toLane="0" via=":207_12_0" dir="l" state="m"/>
    <connection from=":207_12" to="-209" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":207_6" to="-232" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":207_7" to="238" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":207_8" to="-211" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":207_9" to="-209" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":207_10" to="-232" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":207_11" to="238" fromLane="0" toLane="0" via=":207_13_0" dir="l" state="m"/>
    <connection from=":207_13" to="238" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":212_0" to="240" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":212_1" to="-213" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":212_1" to="-213" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":212_3" to="241" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":212_4" to="243" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":212_5" to="240" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":212_5" to="240" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":212_7" to="-213" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":212_8" to="241" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":212_9" to="243" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":212_10" to="240" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":212_11" to="-213" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":212_12" to="241" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":212_13" to="243" fromLane="0" toLane="0" via=":212_14_0" dir="l" state="m"/>
    <connection from=":212_14" to="243" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":216_0" to="-217" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":216_1" to="-240" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":216_2" to="248" fromLane="0" toLane="0" via=":216_12_0" dir="l" state="m"/>
    <connection from=":216_12" to="248" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":216_3" to="245" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":216_4" to="-217" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":216_5" to="-240" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":216_6" to="248" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":216_7" to="245" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":216_8" to="-217" fromLane="0" toLane="0" via=":216_13_0" dir="L" state="m"/>
    <connection from=":216_13" to="-217" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":216_9" to="-240" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":216_10" to="248" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":216_11" to="245" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":219_0" to="-222" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":219_1" to="-221" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":219_2" to="258" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":219_3" to="257" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":219_4" to="-222" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":219_5" to="-221" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":219_6" to="258" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":219_7" to="257" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":219_8" to="-222" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":219_9" to="-221" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":219_10" to="258" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":219_11" to="257" fromLane="0" toLane="0" via=":219_12_0" dir="l" state="m"/>
    <connection from=":219_12" to="257" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":22_0" to="-28" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":22_1" to="-24" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":22_2" to="69" fromLane="0" toLane="0" via=":22_12_0" dir="l" state="m"/>
    <connection from=":22_12" to="69" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":22_3" to="67" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":22_4" to="-28" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":22_5" to="-24" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":22_6" to="69" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":22_7" to="67" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":22_8" to="-28" fromLane="0" toLane="0" via=":22_13_0" dir="l" state="m"/>
    <connection from=":22_13" to="-28" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":22_9" to="-24" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":22_10" to="69" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":22_11" to="67" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":223_0" to="-224" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":223_1" to="-257" fromLane="0" toLane="0" via=":223_6_0" dir="L" state="m"/>
    <connection from=":223_6" to="-257" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":223_2" to="260" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":223_3" to="-224" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":223_4" to="-257" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":223_5" to="260" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":226_0" to="-228" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":226_1" to="-227" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":226_2" to="264" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":226_3" to="262" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":226_4" to="-228" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":226_5" to="-227" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":226_6" to="264" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":226_7" to="262" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":226_8" to="-228" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":226_9" to="-227" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":226_10" to="264" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":226_11" to="262" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":229_0" to="-230" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":229_1" to="-262" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":229_2" to="265" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":229_3" to="-230" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":229_4" to="-262" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":229_5" to="265" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":233_0" to="-235" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":233_1" to="270" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":233_2" to="268" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":233_3" to="-235" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":233_4" to="270" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":233_5" to="268" fromLane="0" toLane="0" via=":233_6_0" dir="l" state="m"/>
    <connection from=":233_6" to="268" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":236_0" to="-241" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":236_1" to="-238" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":236_2" to="-271" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":236_3" to="277" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":236_4" to="-241" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":236_5" to="-238" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":236_6" to="-271" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":236_7" to="277" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":236_8" to="-241" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":236_9" to="-238" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":236_10" to="-271" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":236_11" to="277" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":242_0" to="-243" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":242_1" to="278" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":242_2" to="280" fromLane="0" toLane="0" via=":242_12_0" dir="l" state="m"/>
    <connection from=":242_12" to="280" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":242_3" to="282" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":242_4" to="-243" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":242_5" to="278" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":242_6" to="280" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":242_7" to="282" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":242_8" to="-243" fromLane="0" toLane="0" via=":242_13_0" dir="l" state="m"/>
    <connection from=":242_13" to="-243" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":242_9" to="278" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":242_10" to="280" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":242_11" to="282" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":244_0" to="-245" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":244_1" to="250" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":244_2" to="253" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":244_3" to="256" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":244_4" to="-245" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":244_5" to="250" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":244_6" to="253" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":244_7" to="256" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":244_8" to="-245" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":244_9" to="250" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":244_10" to="253" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":244_11" to="256" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":246_0" to="-250" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":246_1" to="-248" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":246_2" to="284" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":246_3" to="283" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":246_4" to="-250" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":246_5" to="-248" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":246_6" to="284" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":246_7" to="283" fromLane="0" toLane="0" via=":246_12_0" dir="L" state="m"/>
    <connection from=":246_12" to="283" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":246_8" to="-250" fromLane="0" toLane="0" via=":246_13_0" dir="l" state="m"/>
    <connection from=":246_13" to="-250" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":246_9" to="-248" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":246_10" to="284" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":246_11" to="283" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":25_0" to="27" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":25_1" to="28" fromLane="0" toLane="0" via=":25_6_0" dir="l" state="m"/>
    <connection from=":25_6" to="28" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":25_2" to="30" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":25_3" to="27" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":25_4" to="28" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":25_5" to="30" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":251_0" to="285" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":251_1" to="-253" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":251_2" to="-283" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":251_3" to="288" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":251_4" to="285" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":251_5" to="-253" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":251_6" to="-283" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":251_7" to="288" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":251_8" to="285" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":251_9" to="-253" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":251_10" to="-283" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":251_11" to="288" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":254_0" to="-258" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":254_0" to="-258" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":254_2" to="-256" fromLane="0" toLane="0" via=":254_14_0" dir="L" state="m"/>
    <connection from=":254_14" to="-256" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":254_3" to="-285" fromLane="0" toLane="0" via=":254_15_0" dir="l" state="m"/>
    <connection from=":254_15" to="-285" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":254_4" to="289" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":254_5" to="-258" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":254_6" to="-256" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":254_7" to="-285" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":254_8" to="289" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":254_9" to="-258" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":254_10" to="-256" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":254_11" to="-285" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":254_12" to="289" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":254_12" to="289" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":259_0" to="-260" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":259_1" to="290" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":259_2" to="292" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":259_3" to="-260" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":259_4" to="290" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":259_5" to="292" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":26_0" to="-27" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":26_1" to="35" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":26_2" to="32" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":26_3" to="-27" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":26_4" to="35" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":26_5" to="32" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":263_0" to="-265" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":263_1" to="-264" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":263_2" to="298" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":263_3" to="295" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":263_4" to="-265" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":263_5" to="-264" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":263_6" to="298" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":263_7" to="295" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":263_8" to="-265" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":263_9" to="-264" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":263_10" to="298" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":263_11" to="295" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":266_0" to="271" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":266_1" to="-268" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":266_2" to="274" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":266_3" to="271" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":266_4" to="-268" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":266_5" to="274" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":269_0" to="-270" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":269_1" to="-299" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":269_2" to="305" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":269_3" to="-270" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":269_4" to="-299" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":269_5" to="305" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":272_0" to="306" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":272_1" to="-274" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":272_2" to="308" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":272_3" to="311" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":272_4" to="306" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":272_5" to="-274" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":272_6" to="308" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":272_7" to="311" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":272_8" to="306" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":272_9" to="-274" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":272_10" to="308" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":272_11" to="311" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":275_0" to="-278" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":275_1" to="-277" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":275_2" to="-306" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":275_3" to="313" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":275_4" to="-278" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":275_4" to="-278" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":275_6" to="-277" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":275_7" to="-306" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":275_8" to="313" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":275_9" to="-278" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":275_10" to="-277" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":275_11" to="-306" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":275_12" to="313" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":279_0" to="-280" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":279_1" to="-313" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":279_2" to="314" fromLane="0" toLane="0" via=":279_12_0" dir="l" state="m"/>
    <connection from=":279_12" to="314" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":279_3" to="317" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":279_4" to="-280" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":279_5" to="-313" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":279_6" to="314" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":279_7" to="317" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":279_8" to="-280" fromLane="0" toLane="0" via=":279_13_0" dir="l" state="m"/>
    <connection from=":279_13" to="-280" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":279_9" to="-313" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":279_10" to="314" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":279_11" to="317" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":281_0" to="-284" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":281_1" to="-282" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":281_2" to="321" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":281_3" to="319" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":281_4" to="-284" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":281_5" to="-282" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":281_6" to="321" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":281_7" to="319" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":281_8" to="-284" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":281_9" to="-282" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":281_10" to="321" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":281_11" to="319" fromLane="0" toLane="0" via=":281_12_0" dir="l" state="m"/>
    <connection from=":281_12" to="319" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":286_0" to="-290" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":286_1" to="-289" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":286_2" to="-288" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":286_3" to="-290" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":286_4" to="-289" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":286_5" to="-288" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":29_0" to="-30" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":29_1" to="-67" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":29_2" to="70" fromLane="0" toLane="0" via=":29_12_0" dir="l" state="m"/>
    <connection from=":29_12" to="70" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":29_3" to="72" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":29_4" to="-30" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":29_5" to="-67" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":29_6" to="70" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":29_7" to="72" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":29_8" to="-30" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":29_9" to="-67" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":29_10" to="70" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":29_11" to="72" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":291_0" to="-292" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":291_1" to="328" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":291_2" to="331" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":291_3" to="-292" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":291_4" to="328" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":291_5" to="331" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":293_0" to="299" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":293_1" to="-295" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":293_2" to="301" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":293_3" to="304" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":293_4" to="299" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":293_5" to="-295" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":293_6" to="301" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":293_7" to="304" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":293_8" to="299" fromLane="0" toLane="0" via=":293_12_0" dir="l" state="m"/>
    <connection from=":293_12" to="299" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":293_9" to="-295" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":293_10" to="301" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":293_11" to="304" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":296_0" to="333" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":296_1" to="-298" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":300_0" to="334" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":300_1" to="-301" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":300_2" to="-333" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":300_3" to="334" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":300_4" to="-301" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":300_5" to="-333" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":302_0" to="-308" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":302_1" to="-305" fromLane="0" toLane="0" via=":302_12_0" dir="L" state="m"/>
    <connection from=":302_12" to="-305" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":302_2" to="-304" fromLane="0" toLane="0" via=":302_13_0" dir="l" state="m"/>
    <connection from=":302_13" to="-304" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":302_3" to="-334" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":302_4" to="-308" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":302_5" to="-305" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":302_6" to="-304" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":302_7" to="-334" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":302_8" to="-308" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":302_9" to="-305" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":302_10" to="-304" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":302_11" to="-334" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":309_0" to="-314" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":309_1" to="-311" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":309_2" to="-337" fromLane="0" toLane="0" via=":309_12_0" dir="L" state="m"/>
    <connection from=":309_12" to="-337" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":309_3" to="338" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":309_4" to="-314" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":309_5" to="-311" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":309_6" to="-337" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":309_7" to="338" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":309_8" to="-314" fromLane="0" toLane="0" via=":309_13_0" dir="l" state="m"/>
    <connection from=":309_13" to="-314" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":309_9" to="-311" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":309_10" to="-337" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":309_11" to="338" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":31_0" to="37" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":31_1" to="-32" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":31_1" to="-32" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":31_3" to="39" fromLane="0" toLane="0" via=":31_14_0" dir="l" state="m"/>
    <connection from=":31_14" to="39" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":31_4" to="41" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":31_5" to="37" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":31_6" to="-32" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":31_7" to="39" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":31_8" to="41" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":31_8" to="41" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":31_10" to="37" fromLane="0" toLane="0" via=":31_15_0" dir="l" state="m"/>
    <connection from=":31_15" to="37" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":31_11" to="-32" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":31_12" to="39" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":31_13" to="41" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":315_0" to="340" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":315_1" to="-317" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":315_2" to="-338" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":315_3" to="340" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":315_4" to="-317" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":315_5" to="-338" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":318_0" to="-319" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":318_1" to="322" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":318_2" to="324" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":318_3" to="327" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":318_4" to="-319" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":318_5" to="322" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":318_6" to="324" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":318_7" to="327" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":318_8" to="-319" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":318_9" to="322" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":318_10" to="324" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":318_11" to="327" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":320_0" to="-322" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":320_1" to="-321" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":320_2" to="-340" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":320_3" to="342" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":320_4" to="-322" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":320_5" to="-321" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":320_6" to="-340" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":320_7" to="342" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":320_8" to="-322" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":320_9" to="-321" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":320_10" to="-340" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":320_11" to="342" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":323_0" to="343" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":323_1" to="-324" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":323_2" to="-342" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":323_3" to="343" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":323_4" to="-324" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":323_5" to="-342" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":325_0" to="-328" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":325_1" to="-327" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":325_2" to="-343" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":325_3" to="345" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":325_4" to="-328" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":325_5" to="-327" fromLane="0" toLane="0" via=":325_12_0" dir="l" state="m"/>
    <connection from=":325_12" to="-327" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":325_6" to="-343" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":325_7" to="345" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":325_8" to="-328" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":325_9" to="-327" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":325_10" to="-343" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":325_11" to="345" fromLane="0" toLane="0" via=":325_13_0" dir="l" state="m"/>
    <connection from=":325_13" to="345" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":329_0" to="-331" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":329_1" to="-345" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":33_0" to="-39" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":33_1" to="-35" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":33_2" to="75" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":33_3" to="-39" fromLane="0" toLane="0" via=":33_6_0" dir="l" state="m"/>
    <connection from=":33_6" to="-39" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":33_4" to="-35" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":33_5" to="75" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":335_0" to="337" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":36_0" to="-37" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":36_1" to="46" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":36_2" to="44" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":36_3" to="-37" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":36_4" to="46" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":36_5" to="44" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":4_0" to="-5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4_1" to="53" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4_1" to="53" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":40_0" to="-48" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":40_1" to="-46" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":40_2" to="-41" fromLane="0" toLane="1" via=":40_14_0" dir="L" state="m"/>
    <connection from=":40_14" to="-41" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":40_3" to="84" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":40_4" to="-48" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":40_5" to="-46" fromLane="0" toLane="0" via=":40_15_0" dir="l" state="m"/>
    <connection from=":40_15" to="-46" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":40_6" to="-41" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":40_7" to="84" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":40_7" to="84" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":40_9" to="-48" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":40_10" to="-46" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":40_11" to="-41" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":40_11" to="-41" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":40_13" to="84" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":42_0" to="-44" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":42_1" to="48" fromLane="0" toLane="0" via=":42_6_0" dir="l" state="m"/>
    <connection from=":42_6" to="48" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":42_2" to="51" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":42_3" to="-44" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":42_4" to="48" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":42_5" to="51" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":49_0" to="-51" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":49_1" to="-84" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":49_2" to="85" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":49_3" to="88" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":49_4" to="-51" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":49_5" to="-84" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":49_6" to="85" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":49_7" to="88" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":49_8" to="-51" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":49_9" to="-84" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":49_10" to="85" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":49_11" to="88" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":52_0" to="-53" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":52_0" to="-53" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":52_2" to="91" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":52_3" to="89" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":52_4" to="-53" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":52_4" to="-53" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":52_6" to="91" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":52_6" to="91" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":52_8" to="89" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":55_0" to="-56" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":55_0" to="-56" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":55_2" to="-89" fromLane="0" toLane="0" via=":55_14_0" dir="L" state="m"/>
    <connection from=":55_14" to="-89" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":55_3" to="92" fromLane="0" toLane="0" via=":55_15_0" dir="l" state="m"/>
    <connection from=":55_15" to="92" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":55_4" to="94" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":55_5" to="-56" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":55_6" to="-89" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":55_7" to="92" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":55_8" to="94" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":55_9" to="-56" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":55_10" to="-89" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":55_11" to="92" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":55_12" to="94" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":55_12" to="94" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":57_0" to="-62" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":57_1" to="-60" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":57_1" to="-60" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":57_3" to="-58" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":57_4" to="97" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":57_5" to="-62" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":57_6" to="-60" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":57_7" to="-58" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":57_8" to="97" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":57_9" to="-62" fromLane="0" toLane="0" via=":57_13_0" dir="l" state="m"/>
    <connection from=":57_13" to="-62" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":57_10" to="-60" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":57_11" to="-58" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":57_12" to="97" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":6_0" to="-7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":6_1" to="12" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":63_0" to="99" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":63_1" to="-65" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":63_1" to="-65" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":63_3" to="101" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":63_3" to="101" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":63_5" to="99" fromLane="0" toLane="0" via=":63_8_0" dir="l" state="m"/>
    <connection from=":63_8" to="99" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":63_6" to="-65" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":63_7" to="101" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":68_0" to="-70" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":68_1" to="-69" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":68_2" to="-99" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":68_3" to="-70" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":68_4" to="-69" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":68_5" to="-99" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":71_0" to="-72" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":71_1" to="104" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":71_2" to="106" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":71_3" to="108" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":71_4" to="-72" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":71_5" to="104" fromLane="0" toLane="0" via=":71_12_0" dir="l" state="m"/>
    <connection from=":71_12" to="104" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":71_6" to="106" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":71_7" to="108" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":71_8" to="-72" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":71_9" to="104" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":71_10" to="106" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":71_11" to="108" fromLane="0" toLane="0" via=":71_13_0" dir="L" state="m"/>
    <connection from=":71_13" to="108" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":73_0" to="-77" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":73_1" to="-75" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":73_2" to="109" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":73_3" to="-77" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":73_4" to="-75" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":73_5" to="109" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":76_0" to="77" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":76_0" to="77" fromLane="1" toLane="1" dir="L" state="M"/>
    <connection from=":76_2" to="80" fromLane="0" toLane="0" via=":76_8_0" dir="l" state="m"/>
    <connection from=":76_8" to="80" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":76_3" to="82" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":76_4" to="77" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":76_5" to="80" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":76_6" to="82" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":76_6" to="82" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":78_0" to="-80" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":78_1" to="-109" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":78_2" to="111" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":78_3" to="-80" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":78_4" to="-109" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":78_5" to="111" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":8_0" to="54" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":8_1" to="-10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":8_2" to="56" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":8_3" to="58" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":8_4" to="54" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":8_4" to="54" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":8_6" to="-10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":8_7" to="56" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":8_8" to="58" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":8_8" to="58" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":8_10" to="54" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":8_11" to="-10" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":8_12" to="56" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":8_12" to="56" fromLane="1" toLane="1" dir="L" state="M"/>
    <connection from=":8_14" to="58" fromLane="0" toLane="1" via=":8_15_0" dir="l" state="m"/>
    <connection from=":8_15" to="58" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":81_0" to="-85" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":81_1" to="-82" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":81_2" to="114" fromLane="0" toLane="0" via=":81_12_0" dir="l" state="m"/>
    <connection from=":81_12" to="114" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":81_3" to="112" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":81_4" to="-85" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":81_5" to="-82" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":81_6" to="114" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":81_7" to="112" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":81_8" to="-85" fromLane="0" toLane="0" via=":81_13_0" dir="l" state="m"/>
    <connection from=":81_13" to="-85" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":81_9" to="-82" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":81_10" to="114" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":81_11" to="112" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":86_0" to="-88" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":86_1" to="-112" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":86_2" to="115" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":86_3" to="117" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":86_4" to="-88" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":86_5" to="-112" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":86_6" to="115" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":86_7" to="117" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":86_8" to="-88" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":86_9" to="-112" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":86_10" to="115" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":86_11" to="117" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":90_0" to="-92" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":90_1" to="-91" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":90_2" to="120" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":90_3" to="-92" fromLane="0" toLane="0" via=":90_6_0" dir="l" state="m"/>
    <connection from=":90_6" to="-92" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":90_4" to="-91" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":90_5" to="120" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":93_0" to="121" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":93_1" to="-94" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":93_2" to="123" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":93_3" to="126" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":93_4" to="121" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":93_5" to="-94" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":93_6" to="123" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":93_7" to="126" fromLane="0" toLane="0" via=":93_12_0" dir="L" state="m"/>
    <connection from=":93_12" to="126" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":93_8" to="121" fromLane="0" toLane="0" via=":93_13_0" dir="l" state="m"/>
    <connection from=":93_13" to="121" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":93_9" to="-94" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":93_10" to="123" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":93_11" to="126" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":95_0" to="128" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":95_1" to="-97" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":95_2" to="-121" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":95_3" to="129" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":95_4" to="128" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":95_5" to="-97" fromLane="0" toLane="0" via=":95_12_0" dir="L" state="m"/>
    <connection from=":95_12" to="-97" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":95_6" to="-121" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":95_7" to="129" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":95_8" to="128" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":95_9" to="-97" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":95_10" to="-121" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":95_11" to="129" fromLane="0" toLane="0" via=":95_13_0" dir="l" state="m"/>
    <connection from=":95_13" to="129" fromLane="0" toLane="0" dir="l" state="M"/>

</net>
