<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-14T19:58:13.350603+00:00 by Eclipse SUMO netgenerate 1.28.0
<netgenerateConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netgenerateConfiguration.xsd">

    <grid_network>
        <grid value="true"/>
        <grid.number value="5"/>
        <grid.length value="100"/>
        <grid.attach-length value="100"/>
    </grid_network>

    <output>
        <output-file value="urban_grid.net.xml"/>
    </output>

    <building_defaults>
        <default.lanenumber value="2"/>
        <default.lanewidth value="3.2"/>
    </building_defaults>

    <tls_building>
        <tls.set value="A0,A1,A2,A3,A4,B0,B1,B2,B3,B4,C0,C1,C2,C3,C4,D0,D1,D2,D3,D4,E0,E1,E2,E3,E4"/>
    </tls_building>

</netgenerateConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,600.00,600.00" origBoundary="0.00,0.00,600.00,600.00" projParameter="!"/>

    <edge id=":A0_0" function="internal">
        <lane id=":A0_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="95.20,110.40 94.85,107.95 93.80,106.20 92.05,105.15 89.60,104.80"/>
    </edge>
    <edge id=":A0_1" function="internal">
        <lane id=":A0_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="95.20,110.40 95.20,89.60"/>
        <lane id=":A0_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="98.40,110.40 98.40,89.60"/>
    </edge>
    <edge id=":A0_3" function="internal">
        <lane id=":A0_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="98.40,110.40 99.11,105.44"/>
    </edge>
    <edge id=":A0_4" function="internal">
        <lane id=":A0_4_0" index="0" speed="3.65" length="1.44" width="3.20" shape="98.40,110.40 99.20,109.20"/>
    </edge>
    <edge id=":A0_20" function="internal">
        <lane id=":A0_20_0" index="0" speed="9.26" length="14.34" width="3.20" shape="99.11,105.44 99.15,105.15 101.40,101.40 105.15,99.15 110.40,98.40"/>
    </edge>
    <edge id=":A0_21" function="internal">
        <lane id=":A0_21_0" index="0" speed="3.65" length="3.23" width="3.20" shape="99.20,109.20 100.00,108.80 100.80,109.20 101.60,110.40"/>
    </edge>
    <edge id=":A0_5" function="internal">
        <lane id=":A0_5_0" index="0" speed="6.51" length="9.03" width="3.20" shape="110.40,104.80 107.95,105.15 106.20,106.20 105.15,107.95 104.80,110.40"/>
    </edge>
    <edge id=":A0_6" function="internal">
        <lane id=":A0_6_0" index="0" speed="13.89" length="20.80" width="3.20" shape="110.40,104.80 89.60,104.80"/>
        <lane id=":A0_6_1" index="1" speed="13.89" length="20.80" width="3.20" shape="110.40,101.60 89.60,101.60"/>
    </edge>
    <edge id=":A0_8" function="internal">
        <lane id=":A0_8_0" index="0" speed="9.26" length="5.01" width="3.20" shape="110.40,101.60 105.44,100.89"/>
    </edge>
    <edge id=":A0_9" function="internal">
        <lane id=":A0_9_0" index="0" speed="3.65" length="1.44" width="3.20" shape="110.40,101.60 109.20,100.80"/>
    </edge>
    <edge id=":A0_22" function="internal">
        <lane id=":A0_22_0" index="0" speed="9.26" length="14.34" width="3.20" shape="105.44,100.89 105.15,100.85 101.40,98.60 99.15,94.85 98.40,89.60"/>
    </edge>
    <edge id=":A0_23" function="internal">
        <lane id=":A0_23_0" index="0" speed="3.65" length="3.23" width="3.20" shape="109.20,100.80 108.80,100.00 109.20,99.20 110.40,98.40"/>
    </edge>
    <edge id=":A0_10" function="internal">
        <lane id=":A0_10_0" index="0" speed="6.51" length="9.03" width="3.20" shape="104.80,89.60 105.15,92.05 106.20,93.80 107.95,94.85 110.40,95.20"/>
    </edge>
    <edge id=":A0_11" function="internal">
        <lane id=":A0_11_0" index="0" speed="13.89" length="20.80" width="3.20" shape="104.80,89.60 104.80,110.40"/>
        <lane id=":A0_11_1" index="1" speed="13.89" length="20.80" width="3.20" shape="101.60,89.60 101.60,110.40"/>
    </edge>
    <edge id=":A0_13" function="internal">
        <lane id=":A0_13_0" index="0" speed="9.26" length="5.01" width="3.20" shape="101.60,89.60 100.89,94.56"/>
    </edge>
    <edge id=":A0_14" function="internal">
        <lane id=":A0_14_0" index="0" speed="3.65" length="1.44" width="3.20" shape="101.60,89.60 100.80,90.80"/>
    </edge>
    <edge id=":A0_24" function="internal">
        <lane id=":A0_24_0" index="0" speed="9.26" length="14.34" width="3.20" shape="100.89,94.56 100.85,94.85 98.60,98.60 94.85,100.85 89.60,101.60"/>
    </edge>
    <edge id=":A0_25" function="internal">
        <lane id=":A0_25_0" index="0" speed="3.65" length="3.23" width="3.20" shape="100.80,90.80 100.00,91.20 99.20,90.80 98.40,89.60"/>
    </edge>
    <edge id=":A0_15" function="internal">
        <lane id=":A0_15_0" index="0" speed="6.51" length="9.03" width="3.20" shape="89.60,95.20 92.05,94.85 93.80,93.80 94.85,92.05 95.20,89.60"/>
    </edge>
    <edge id=":A0_16" function="internal">
        <lane id=":A0_16_0" index="0" speed="13.89" length="20.80" width="3.20" shape="89.60,95.20 110.40,95.20"/>
        <lane id=":A0_16_1" index="1" speed="13.89" length="20.80" width="3.20" shape="89.60,98.40 110.40,98.40"/>
    </edge>
    <edge id=":A0_18" function="internal">
        <lane id=":A0_18_0" index="0" speed="9.26" length="5.01" width="3.20" shape="89.60,98.40 94.56,99.11"/>
    </edge>
    <edge id=":A0_19" function="internal">
        <lane id=":A0_19_0" index="0" speed="3.65" length="1.44" width="3.20" shape="89.60,98.40 90.80,99.20"/>
    </edge>
    <edge id=":A0_26" function="internal">
        <lane id=":A0_26_0" index="0" speed="9.26" length="14.34" width="3.20" shape="94.56,99.11 94.85,99.15 98.60,101.40 100.85,105.15 101.60,110.40"/>
    </edge>
    <edge id=":A0_27" function="internal">
        <lane id=":A0_27_0" index="0" speed="3.65" length="3.23" width="3.20" shape="90.80,99.20 91.20,100.00 90.80,100.80 89.60,101.60"/>
    </edge>
    <edge id=":A1_0" function="internal">
        <lane id=":A1_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="95.20,210.40 94.85,207.95 93.80,206.20 92.05,205.15 89.60,204.80"/>
    </edge>
    <edge id=":A1_1" function="internal">
        <lane id=":A1_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="95.20,210.40 95.20,189.60"/>
        <lane id=":A1_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="98.40,210.40 98.40,189.60"/>
    </edge>
    <edge id=":A1_3" function="internal">
        <lane id=":A1_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="98.40,210.40 99.11,205.44"/>
    </edge>
    <edge id=":A1_4" function="internal">
        <lane id=":A1_4_0" index="0" speed="3.65" length="1.44" width="3.20" shape="98.40,210.40 99.20,209.20"/>
    </edge>
    <edge id=":A1_20" function="internal">
        <lane id=":A1_20_0" index="0" speed="9.26" length="14.34" width="3.20" shape="99.11,205.44 99.15,205.15 101.40,201.40 105.15,199.15 110.40,198.40"/>
    </edge>
    <edge id=":A1_21" function="internal">
        <lane id=":A1_21_0" index="0" speed="3.65" length="3.23" width="3.20" shape="99.20,209.20 100.00,208.80 100.80,209.20 101.60,210.40"/>
    </edge>
    <edge id=":A1_5" function="internal">
        <lane id=":A1_5_0" index="0" speed="6.51" length="9.03" width="3.20" shape="110.40,204.80 107.95,205.15 106.20,206.20 105.15,207.95 104.80,210.40"/>
    </edge>
    <edge id=":A1_6" function="internal">
        <lane id=":A1_6_0" index="0" speed="13.89" length="20.80" width="3.20" shape="110.40,204.80 89.60,204.80"/>
        <lane id=":A1_6_1" index="1" speed="13.89" length="20.80" width="3.20" shape="110.40,201.60 89.60,201.60"/>
    </edge>
    <edge id=":A1_8" function="internal">
        <lane id=":A1_8_0" index="0" speed="9.26" length="5.01" width="3.20" shape="110.40,201.60 105.44,200.89"/>
    </edge>
    <edge id=":A1_9" function="internal">
        <lane id=":A1_9_0" index="0" speed="3.65" length="1.44" width="3.20" shape="110.40,201.60 109.20,200.80"/>
    </edge>
    <edge id=":A1_22" function="internal">
        <lane id=":A1_22_0" index="0" speed="9.26" length="14.34" width="3.20" shape="105.44,200.89 105.15,200.85 101.40,198.60 99.15,194.85 98.40,189.60"/>
    </edge>
    <edge id=":A1_23" function="internal">
        <lane id=":A1_23_0" index="0" speed="3.65" length="3.23" width="3.20" shape="109.20,200.80 108.80,200.00 109.20,199.20 110.40,198.40"/>
    </edge>
    <edge id=":A1_10" function="internal">
        <lane id=":A1_10_0" index="0" speed="6.51" length="9.03" width="3.20" shape="104.80,189.60 105.15,192.05 106.20,193.80 107.95,194.85 110.40,195.20"/>
    </edge>
    <edge id=":A1_11" function="internal">
        <lane id=":A1_11_0" index="0" speed="13.89" length="20.80" width="3.20" shape="104.80,189.60 104.80,210.40"/>
        <lane id=":A1_11_1" index="1" speed="13.89" length="20.80" width="3.20" shape="101.60,189.60 101.60,210.40"/>
    </edge>
    <edge id=":A1_13" function="internal">
        <lane id=":A1_13_0" index="0" speed="9.26" length="5.01" width="3.20" shape="101.60,189.60 100.89,194.56"/>
    </edge>
    <edge id=":A1_14" function="internal">
        <lane id=":A1_14_0" index="0" speed="3.65" length="1.44" width="3.20" shape="101.60,189.60 100.80,190.80"/>
    </edge>
    <edge id=":A1_24" function="internal">
        <lane id=":A1_24_0" index="0" speed="9.26" length="14.34" width="3.20" shape="100.89,194.56 100.85,194.85 98.60,198.60 94.85,200.85 89.60,201.60"/>
    </edge>
    <edge id=":A1_25" function="internal">
        <lane id=":A1_25_0" index="0" speed="3.65" length="3.23" width="3.20" shape="100.80,190.80 100.00,191.20 99.20,190.80 98.40,189.60"/>
    </edge>
    <edge id=":A1_15" function="internal">
        <lane id=":A1_15_0" index="0" speed="6.51" length="9.03" width="3.20" shape="89.60,195.20 92.05,194.85 93.80,193.80 94.85,192.05 95.20,189.60"/>
    </edge>
    <edge id=":A1_16" function="internal">
        <lane id=":A1_16_0" index="0" speed="13.89" length="20.80" width="3.20" shape="89.60,195.20 110.40,195.20"/>
        <lane id=":A1_16_1" index="1" speed="13.89" length="20.80" width="3.20" shape="89.60,198.40 110.40,198.40"/>
    </edge>
    <edge id=":A1_18" function="internal">
        <lane id=":A1_18_0" index="0" speed="9.26" length="5.01" width="3.20" shape="89.60,198.40 94.56,199.11"/>
    </edge>
    <edge id=":A1_19" function="internal">
        <lane id=":A1_19_0" index="0" speed="3.65" length="1.44" width="3.20" shape="89.60,198.40 90.80,199.20"/>
    </edge>
    <edge id=":A1_26" function="internal">
        <lane id=":A1_26_0" index="0" speed="9.26" length="14.34" width="3.20" shape="94.56,199.11 94.85,199.15 98.60,201.40 100.85,205.15 101.60,210.40"/>
    </edge>
    <edge id=":A1_27" function="internal">
        <lane id=":A1_27_0" index="0" speed="3.65" length="3.23" width="3.20" shape="90.80,199.20 91.20,200.00 90.80,200.80 89.60,201.60"/>
    </edge>
    <edge id=":A2_0" function="internal">
        <lane id=":A2_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="95.20,310.40 94.85,307.95 93.80,306.20 92.05,305.15 89.60,304.80"/>
    </edge>
    <edge id=":A2_1" function="internal">
        <lane id=":A2_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="95.20,310.40 95.20,289.60"/>
        <lane id=":A2_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="98.40,310.40 98.40,289.60"/>
    </edge>
    <edge id=":A2_3" function="internal">
        <lane id=":A2_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="98.40,310.40 99.11,305.44"/>
    </edge>
    <edge id=":A2_4" function="internal">
        <lane id=":A2_4_0" index="0" speed="3.65" length="1.44" width="3.20" shape="98.40,310.40 99.20,309.20"/>
    </edge>
    <edge id=":A2_20" function="internal">
        <lane id=":A2_20_0" index="0" speed="9.26" length="14.34" width="3.20" shape="99.11,305.44 99.15,305.15 101.40,301.40 105.15,299.15 110.40,298.40"/>
    </edge>
    <edge id=":A2_21" function="internal">
        <lane id=":A2_21_0" index="0" speed="3.65" length="3.23" width="3.20" shape="99.20,309.20 100.00,308.80 100.80,309.20 101.60,310.40"/>
    </edge>
    <edge id=":A2_5" function="internal">
        <lane id=":A2_5_0" index="0" speed="6.51" length="9.03" width="3.20" shape="110.40,304.80 107.95,305.15 106.20,306.20 105.15,307.95 104.80,310.40"/>
    </edge>
    <edge id=":A2_6" function="internal">
        <lane id=":A2_6_0" index="0" speed="13.89" length="20.80" width="3.20" shape="110.40,304.80 89.60,304.80"/>
        <lane id=":A2_6_1" index="1" speed="13.89" length="20.80" width="3.20" shape="110.40,301.60 89.60,301.60"/>
    </edge>
    <edge id=":A2_8" function="internal">
        <lane id=":A2_8_0" index="0" speed="9.26" length="5.01" width="3.20" shape="110.40,301.60 105.44,300.89"/>
    </edge>
    <edge id=":A2_9" function="internal">
        <lane id=":A2_9_0" index="0" speed="3.65" length="1.44" width="3.20" shape="110.40,301.60 109.20,300.80"/>
    </edge>
    <edge id=":A2_22" function="internal">
        <lane id=":A2_22_0" index="0" speed="9.26" length="14.34" width="3.20" shape="105.44,300.89 105.15,300.85 101.40,298.60 99.15,294.85 98.40,289.60"/>
    </edge>
    <edge id=":A2_23" function="internal">
        <lane id=":A2_23_0" index="0" speed="3.65" length="3.23" width="3.20" shape="109.20,300.80 108.80,300.00 109.20,299.20 110.40,298.40"/>
    </edge>
    <edge id=":A2_10" function="internal">
        <lane id=":A2_10_0" index="0" speed="6.51" length="9.03" width="3.20" shape="104.80,289.60 105.15,292.05 106.20,293.80 107.95,294.85 110.40,295.20"/>
    </edge>
    <edge id=":A2_11" function="internal">
        <lane id=":A2_11_0" index="0" speed="13.89" length="20.80" width="3.20" shape="104.80,289.60 104.80,310.40"/>
        <lane id=":A2_11_1" index="1" speed="13.89" length="20.80" width="3.20" shape="101.60,289.60 101.60,310.40"/>
    </edge>
    <edge id=":A2_13" function="internal">
        <lane id=":A2_13_0" index="0" speed="9.26" length="5.01" width="3.20" shape="101.60,289.60 100.89,294.56"/>
    </edge>
    <edge id=":A2_14" function="internal">
        <lane id=":A2_14_0" index="0" speed="3.65" length="1.44" width="3.20" shape="101.60,289.60 100.80,290.80"/>
    </edge>
    <edge id=":A2_24" function="internal">
        <lane id=":A2_24_0" index="0" speed="9.26" length="14.34" width="3.20" shape="100.89,294.56 100.85,294.85 98.60,298.60 94.85,300.85 89.60,301.60"/>
    </edge>
    <edge id=":A2_25" function="internal">
        <lane id=":A2_25_0" index="0" speed="3.65" length="3.23" width="3.20" shape="100.80,290.80 100.00,291.20 99.20,290.80 98.40,289.60"/>
    </edge>
    <edge id=":A2_15" function="internal">
        <lane id=":A2_15_0" index="0" speed="6.51" length="9.03" width="3.20" shape="89.60,295.20 92.05,294.85 93.80,293.80 94.85,292.05 95.20,289.60"/>
    </edge>
    <edge id=":A2_16" function="internal">
        <lane id=":A2_16_0" index="0" speed="13.89" length="20.80" width="3.20" shape="89.60,295.20 110.40,295.20"/>
        <lane id=":A2_16_1" index="1" speed="13.89" length="20.80" width="3.20" shape="89.60,298.40 110.40,298.40"/>
    </edge>
    <edge id=":A2_18" function="internal">
        <lane id=":A2_18_0" index="0" speed="9.26" length="5.01" width="3.20" shape="89.60,298.40 94.56,299.11"/>
    </edge>
    <edge id=":A2_19" function="internal">
        <lane id=":A2_19_0" index="0" speed="3.65" length="1.44" width="3.20" shape="89.60,298.40 90.80,299.20"/>
    </edge>
    <edge id=":A2_26" function="internal">
        <lane id=":A2_26_0" index="0" speed="9.26" length="14.34" width="3.20" shape="94.56,299.11 94.85,299.15 98.60,301.40 100.85,305.15 101.60,310.40"/>
    </edge>
    <edge id=":A2_27" function="internal">
        <lane id=":A2_27_0" index="0" speed="3.65" length="3.23" width="3.20" shape="90.80,299.20 91.20,300.00 90.80,300.80 89.60,301.60"/>
    </edge>
    <edge id=":A3_0" function="internal">
        <lane id=":A3_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="95.20,410.40 94.85,407.95 93.80,406.20 92.05,405.15 89.60,404.80"/>
    </edge>
    <edge id=":A3_1" function="internal">
        <lane id=":A3_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="95.20,410.40 95.20,389.60"/>
        <lane id=":A3_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="98.40,410.40 98.40,389.60"/>
    </edge>
    <edge id=":A3_3" function="internal">
        <lane id=":A3_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="98.40,410.40 99.11,405.44"/>
    </edge>
    <edge id=":A3_4" function="internal">
        <lane id=":A3_4_0" index="0" speed="3.65" length="1.44" width="3.20" shape="98.40,410.40 99.20,409.20"/>
    </edge>
    <edge id=":A3_20" function="internal">
        <lane id=":A3_20_0" index="0" speed="9.26" length="14.34" width="3.20" shape="99.11,405.44 99.15,405.15 101.40,401.40 105.15,399.15 110.40,398.40"/>
    </edge>
    <edge id=":A3_21" function="internal">
        <lane id=":A3_21_0" index="0" speed="3.65" length="3.23" width="3.20" shape="99.20,409.20 100.00,408.80 100.80,409.20 101.60,410.40"/>
    </edge>
    <edge id=":A3_5" function="internal">
        <lane id=":A3_5_0" index="0" speed="6.51" length="9.03" width="3.20" shape="110.40,404.80 107.95,405.15 106.20,406.20 105.15,407.95 104.80,410.40"/>
    </edge>
    <edge id=":A3_6" function="internal">
        <lane id=":A3_6_0" index="0" speed="13.89" length="20.80" width="3.20" shape="110.40,404.80 89.60,404.80"/>
        <lane id=":A3_6_1" index="1" speed="13.89" length="20.80" width="3.20" shape="110.40,401.60 89.60,401.60"/>
    </edge>
    <edge id=":A3_8" function="internal">
        <lane id=":A3_8_0" index="0" speed="9.26" length="5.01" width="3.20" shape="110.40,401.60 105.44,400.89"/>
    </edge>
    <edge id=":A3_9" function="internal">
        <lane id=":A3_9_0" index="0" speed="3.65" length="1.44" width="3.20" shape="110.40,401.60 109.20,400.80"/>
    </edge>
    <edge id=":A3_22" function="internal">
        <lane id=":A3_22_0" index="0" speed="9.26" length="14.34" width="3.20" shape="105.44,400.89 105.15,400.85 101.40,398.60 99.15,394.85 98.40,389.60"/>
    </edge>
    <edge id=":A3_23" function="internal">
        <lane id=":A3_23_0" index="0" speed="3.65" length="3.23" width="3.20" shape="109.20,400.80 108.80,400.00 109.20,399.20 110.40,398.40"/>
    </edge>
    <edge id=":A3_10" function="internal">
        <lane id=":A3_10_0" index="0" speed="6.51" length="9.03" width="3.20" shape="104.80,389.60 105.15,392.05 106.20,393.80 107.95,394.85 110.40,395.20"/>
    </edge>
    <edge id=":A3_11" function="internal">
        <lane id=":A3_11_0" index="0" speed="13.89" length="20.80" width="3.20" shape="104.80,389.60 104.80,410.40"/>
        <lane id=":A3_11_1" index="1" speed="13.89" length="20.80" width="3.20" shape="101.60,389.60 101.60,410.40"/>
    </edge>
    <edge id=":A3_13" function="internal">
        <lane id=":A3_13_0" index="0" speed="9.26" length="5.01" width="3.20" shape="101.60,389.60 100.89,394.56"/>
    </edge>
    <edge id=":A3_14" function="internal">
        <lane id=":A3_14_0" index="0" speed="3.65" length="1.44" width="3.20" shape="101.60,389.60 100.80,390.80"/>
    </edge>
    <edge id=":A3_24" function="internal">
        <lane id=":A3_24_0" index="0" speed="9.26" length="14.34" width="3.20" shape="100.89,394.56 100.85,394.85 98.60,398.60 94.85,400.85 89.60,401.60"/>
    </edge>
    <edge id=":A3_25" function="internal">
        <lane id=":A3_25_0" index="0" speed="3.65" length="3.23" width="3.20" shape="100.80,390.80 100.00,391.20 99.20,390.80 98.40,389.60"/>
    </edge>
    <edge id=":A3_15" function="internal">
        <lane id=":A3_15_0" index="0" speed="6.51" length="9.03" width="3.20" shape="89.60,395.20 92.05,394.85 93.80,393.80 94.85,392.05 95.20,389.60"/>
    </edge>
    <edge id=":A3_16" function="internal">
        <lane id=":A3_16_0" index="0" speed="13.89" length="20.80" width="3.20" shape="89.60,395.20 110.40,395.20"/>
        <lane id=":A3_16_1" index="1" speed="13.89" length="20.80" width="3.20" shape="89.60,398.40 110.40,398.40"/>
    </edge>
    <edge id=":A3_18" function="internal">
        <lane id=":A3_18_0" index="0" speed="9.26" length="5.01" width="3.20" shape="89.60,398.40 94.56,399.11"/>
    </edge>
    <edge id=":A3_19" function="internal">
        <lane id=":A3_19_0" index="0" speed="3.65" length="1.44" width="3.20" shape="89.60,398.40 90.80,399.20"/>
    </edge>
    <edge id=":A3_26" function="internal">
        <lane id=":A3_26_0" index="0" speed="9.26" length="14.34" width="3.20" shape="94.56,399.11 94.85,399.15 98.60,401.40 100.85,405.15 101.60,410.40"/>
    </edge>
    <edge id=":A3_27" function="internal">
        <lane id=":A3_27_0" index="0" speed="3.65" length="3.23" width="3.20" shape="90.80,399.20 91.20,400.00 90.80,400.80 89.60,401.60"/>
    </edge>
    <edge id=":A4_0" function="internal">
        <lane id=":A4_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="95.20,510.40 94.85,507.95 93.80,506.20 92.05,505.15 89.60,504.80"/>
    </edge>
    <edge id=":A4_1" function="internal">
        <lane id=":A4_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="95.20,510.40 95.20,489.60"/>
        <lane id=":A4_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="98.40,510.40 98.40,489.60"/>
    </edge>
    <edge id=":A4_3" function="internal">
        <lane id=":A4_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="98.40,510.40 99.11,505.44"/>
    </edge>
    <edge id=":A4_4" function="internal">
        <lane id=":A4_4_0" index="0" speed="3.65" length="1.44" width="3.20" shape="98.40,510.40 99.20,509.20"/>
    </edge>
    <edge id=":A4_20" function="internal">
        <lane id=":A4_20_0" index="0" speed="9.26" length="14.34" width="3.20" shape="99.11,505.44 99.15,505.15 101.40,501.40 105.15,499.15 110.40,498.40"/>
    </edge>
    <edge id=":A4_21" function="internal">
        <lane id=":A4_21_0" index="0" speed="3.65" length="3.23" width="3.20" shape="99.20,509.20 100.00,508.80 100.80,509.20 101.60,510.40"/>
    </edge>
    <edge id=":A4_5" function="internal">
        <lane id=":A4_5_0" index="0" speed="6.51" length="9.03" width="3.20" shape="110.40,504.80 107.95,505.15 106.20,506.20 105.15,507.95 104.80,510.40"/>
    </edge>
    <edge id=":A4_6" function="internal">
        <lane id=":A4_6_0" index="0" speed="13.89" length="20.80" width="3.20" shape="110.40,504.80 89.60,504.80"/>
        <lane id=":A4_6_1" index="1" speed="13.89" length="20.80" width="3.20" shape="110.40,501.60 89.60,501.60"/>
    </edge>
    <edge id=":A4_8" function="internal">
        <lane id=":A4_8_0" index="0" speed="9.26" length="5.01" width="3.20" shape="110.40,501.60 105.44,500.89"/>
    </edge>
    <edge id=":A4_9" function="internal">
        <lane id=":A4_9_0" index="0" speed="3.65" length="1.44" width="3.20" shape="110.40,501.60 109.20,500.80"/>
    </edge>
    <edge id=":A4_22" function="internal">
        <lane id=":A4_22_0" index="0" speed="9.26" length="14.34" width="3.20" shape="105.44,500.89 105.15,500.85 101.40,498.60 99.15,494.85 98.40,489.60"/>
    </edge>
    <edge id=":A4_23" function="internal">
        <lane id=":A4_23_0" index="0" speed="3.65" length="3.23" width="3.20" shape="109.20,500.80 108.80,500.00 109.20,499.20 110.40,498.40"/>
    </edge>
    <edge id=":A4_10" function="internal">
        <lane id=":A4_10_0" index="0" speed="6.51" length="9.03" width="3.20" shape="104.80,489.60 105.15,492.05 106.20,493.80 107.95,494.85 110.40,495.20"/>
    </edge>
    <edge id=":A4_11" function="internal">
        <lane id=":A4_11_0" index="0" speed="13.89" length="20.80" width="3.20" shape="104.80,489.60 104.80,510.40"/>
        <lane id=":A4_11_1" index="1" speed="13.89" length="20.80" width="3.20" shape="101.60,489.60 101.60,510.40"/>
    </edge>
    <edge id=":A4_13" function="internal">
        <lane id=":A4_13_0" index="0" speed="9.26" length="5.01" width="3.20" shape="101.60,489.60 100.89,494.56"/>
    </edge>
    <edge id=":A4_14" function="internal">
        <lane id=":A4_14_0" index="0" speed="3.65" length="1.44" width="3.20" shape="101.60,489.60 100.80,490.80"/>
    </edge>
    <edge id=":A4_24" function="internal">
        <lane id=":A4_24_0" index="0" speed="9.26" length="14.34" width="3.20" shape="100.89,494.56 100.85,494.85 98.60,498.60 94.85,500.85 89.60,501.60"/>
    </edge>
    <edge id=":A4_25" function="internal">
        <lane id=":A4_25_0" index="0" speed="3.65" length="3.23" width="3.20" shape="100.80,490.80 100.00,491.20 99.20,490.80 98.40,489.60"/>
    </edge>
    <edge id=":A4_15" function="internal">
        <lane id=":A4_15_0" index="0" speed="6.51" length="9.03" width="3.20" shape="89.60,495.20 92.05,494.85 93.80,493.80 94.85,492.05 95.20,489.60"/>
    </edge>
    <edge id=":A4_16" function="internal">
        <lane id=":A4_16_0" index="0" speed="13.89" length="20.80" width="3.20" shape="89.60,495.20 110.40,495.20"/>
        <lane id=":A4_16_1" index="1" speed="13.89" length="20.80" width="3.20" shape="89.60,498.40 110.40,498.40"/>
    </edge>
    <edge id=":A4_18" function="internal">
        <lane id=":A4_18_0" index="0" speed="9.26" length="5.01" width="3.20" shape="89.60,498.40 94.56,499.11"/>
    </edge>
    <edge id=":A4_19" function="internal">
        <lane id=":A4_19_0" index="0" speed="3.65" length="1.44" width="3.20" shape="89.60,498.40 90.80,499.20"/>
    </edge>
    <edge id=":A4_26" function="internal">
        <lane id=":A4_26_0" index="0" speed="9.26" length="14.34" width="3.20" shape="94.56,499.11 94.85,499.15 98.60,501.40 100.85,505.15 101.60,510.40"/>
    </edge>
    <edge id=":A4_27" function="internal">
        <lane id=":A4_27_0" index="0" speed="3.65" length="3.23" width="3.20" shape="90.80,499.20 91.20,500.00 90.80,500.80 89.60,501.60"/>
    </edge>
    <edge id=":B0_0" function="internal">
        <lane id=":B0_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="195.20,110.40 194.85,107.95 193.80,106.20 192.05,105.15 189.60,104.80"/>
    </edge>
    <edge id=":B0_1" function="internal">
        <lane id=":B0_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="195.20,110.40 195.20,89.60"/>
        <lane id=":B0_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="198.40,110.40 198.40,89.60"/>
    </edge>
    <edge id=":B0_3" function="internal">
        <lane id=":B0_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="198.40,110.40 199.11,105.44"/>
    </edge>
    <edge id=":B0_4" function="internal">
        <lane id=":B0_4_0" index="0" speed="3.65" length="1.44" width="3.20" shape="198.40,110.40 199.20,109.20"/>
    </edge>
    <edge id=":B0_20" function="internal">
        <lane id=":B0_20_0" index="0" speed="9.26" length="14.34" width="3.20" shape="199.11,105.44 199.15,105.15 201.40,101.40 205.15,99.15 210.40,98.40"/>
    </edge>
    <edge id=":B0_21" function="internal">
        <lane id=":B0_21_0" index="0" speed="3.65" length="3.23" width="3.20" shape="199.20,109.20 200.00,108.80 200.80,109.20 201.60,110.40"/>
    </edge>
    <edge id=":B0_5" function="internal">
        <lane id=":B0_5_0" index="0" speed="6.51" length="9.03" width="3.20" shape="210.40,104.80 207.95,105.15 206.20,106.20 205.15,107.95 204.80,110.40"/>
    </edge>
    <edge id=":B0_6" function="internal">
        <lane id=":B0_6_0" index="0" speed="13.89" length="20.80" width="3.20" shape="210.40,104.80 189.60,104.80"/>
        <lane id=":B0_6_1" index="1" speed="13.89" length="20.80" width="3.20" shape="210.40,101.60 189.60,101.60"/>
    </edge>
    <edge id=":B0_8" function="internal">
        <lane id=":B0_8_0" index="0" speed="9.26" length="5.01" width="3.20" shape="210.40,101.60 205.44,100.89"/>
    </edge>
    <edge id=":B0_9" function="internal">
        <lane id=":B0_9_0" index="0" speed="3.65" length="1.44" width="3.20" shape="210.40,101.60 209.20,100.80"/>
    </edge>
    <edge id=":B0_22" function="internal">
        <lane id=":B0_22_0" index="0" speed="9.26" length="14.34" width="3.20" shape="205.44,100.89 205.15,100.85 201.40,98.60 199.15,94.85 198.40,89.60"/>
    </edge>
    <edge id=":B0_23" function="internal">
        <lane id=":B0_23_0" index="0" speed="3.65" length="3.23" width="3.20" shape="209.20,100.80 208.80,100.00 209.20,99.20 210.40,98.40"/>
    </edge>
    <edge id=":B0_10" function="internal">
        <lane id=":B0_10_0" index="0" speed="6.51" length="9.03" width="3.20" shape="204.80,89.60 205.15,92.05 206.20,93.80 207.95,94.85 210.40,95.20"/>
    </edge>
    <edge id=":B0_11" function="internal">
        <lane id=":B0_11_0" index="0" speed="13.89" length="20.80" width="3.20" shape="204.80,89.60 204.80,110.40"/>
        <lane id=":B0_11_1" index="1" speed="13.89" length="20.80" width="3.20" shape="201.60,89.60 201.60,110.40"/>
    </edge>
    <edge id=":B0_13" function="internal">
        <lane id=":B0_13_0" index="0" speed="9.26" length="5.01" width="3.20" shape="201.60,89.60 200.89,94.56"/>
    </edge>
    <edge id=":B0_14" function="internal">
        <lane id=":B0_14_0" index="0" speed="3.65" length="1.44" width="3.20" shape="201.60,89.60 200.80,90.80"/>
    </edge>
    <edge id=":B0_24" function="internal">
        <lane id=":B0_24_0" index="0" speed="9.26" length="14.34" width="3.20" shape="200.89,94.56 200.85,94.85 198.60,98.60 194.85,100.85 189.60,101.60"/>
    </edge>
    <edge id=":B0_25" function="internal">
        <lane id=":B0_25_0" index="0" speed="3.65" length="3.23" width="3.20" shape="200.80,90.80 200.00,91.20 199.20,90.80 198.40,89.60"/>
    </edge>
    <edge id=":B0_15" function="internal">
        <lane id=":B0_15_0" index="0" speed="6.51" length="9.03" width="3.20" shape="189.60,95.20 192.05,94.85 193.80,93.80 194.85,92.05 195.20,89.60"/>
    </edge>
    <edge id=":B0_16" function="internal">
        <lane id=":B0_16_0" index="0" speed="13.89" length="20.80" width="3.20" shape="189.60,95.20 210.40,95.20"/>
        <lane id=":B0_16_1" index="1" speed="13.89" length="20.80" width="3.20" shape="189.60,98.40 210.40,98.40"/>
    </edge>
    <edge id=":B0_18" function="internal">
        <lane id=":B0_18_0" index="0" speed="9.26" length="5.01" width="3.20" shape="189.60,98.40 194.56,99.11"/>
    </edge>
    <edge id=":B0_19" function="internal">
        <lane id=":B0_19_0" index="0" speed="3.65" length="1.44" width="3.20" shape="189.60,98.40 190.80,99.20"/>
    </edge>
    <edge id=":B0_26" function="internal">
        <lane id=":B0_26_0" index="0" speed="9.26" length="14.34" width="3.20" shape="194.56,99.11 194.85,99.15 198.60,101.40 200.85,105.15 201.60,110.40"/>
    </edge>
    <edge id=":B0_27" function="internal">
        <lane id=":B0_27_0" index="0" speed="3.65" length="3.23" width="3.20" shape="190.80,99.20 191.20,100.00 190.80,100.80 189.60,101.60"/>
    </edge>
    <edge id=":B1_0" function="internal">
        <lane id=":B1_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="195.20,210.40 194.85,207.95 193.80,206.20 192.05,205.15 189.60,204.80"/>
    </edge>
    <edge id=":B1_1" function="internal">
        <lane id=":B1_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="195.20,210.40 195.20,189.60"/>
        <lane id=":B1_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="198.40,210.40 198.40,189.60"/>
    </edge>
    <edge id=":B1_3" function="internal">
        <lane id=":B1_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="198.40,210.40 199.11,205.44"/>
    </edge>
    <edge id=":B1_4" function="internal">
        <lane id=":B1_4_0" index="0" speed="3.65" length="1.44" width="3.20" shape="198.40,210.40 199.20,209.20"/>
    </edge>
    <edge id=":B1_20" function="internal">
        <lane id=":B1_20_0" index="0" speed="9.26" length="14.34" width="3.20" shape="199.11,205.44 199.15,205.15 201.40,201.40 205.15,199.15 210.40,198.40"/>
    </edge>
    <edge id=":B1_21" function="internal">
        <lane id=":B1_21_0" index="0" speed="3.65" length="3.23" width="3.20" shape="199.20,209.20 200.00,208.80 200.80,209.20 201.60,210.40"/>
    </edge>
    <edge id=":B1_5" function="internal">
        <lane id=":B1_5_0" index="0" speed="6.51" length="9.03" width="3.20" shape="210.40,204.80 207.95,205.15 206.20,206.20 205.15,207.95 204.80,210.40"/>
    </edge>
    <edge id=":B1_6" function="internal">
        <lane id=":B1_6_0" index="0" speed="13.89" length="20.80" width="3.20" shape="210.40,204.80 189.60,204.80"/>
        <lane id=":B1_6_1" index="1" speed="13.89" length="20.80" width="3.20" shape="210.40,201.60 189.60,201.60"/>
    </edge>
    <edge id=":B1_8" function="internal">
        <lane id=":B1_8_0" index="0" speed="9.26" length="5.01" width="3.20" shape="210.40,201.60 205.44,200.89"/>
    </edge>
    <edge id=":B1_9" function="internal">
        <lane id=":B1_9_0" index="0" speed="3.65" length="1.44" width="3.20" shape="210.40,201.60 209.20,200.80"/>
    </edge>
    <edge id=":B1_22" function="internal">
        <lane id=":B1_22_0" index="0" speed="9.26" length="14.34" width="3.20" shape="205.44,200.89 205.15,200.85 201.40,198.60 199.15,194.85 198.40,189.60"/>
    </edge>
    <edge id=":B1_23" function="internal">
        <lane id=":B1_23_0" index="0" speed="3.65" length="3.23" width="3.20" shape="209.20,200.80 208.80,200.00 209.20,199.20 210.40,198.40"/>
    </edge>
    <edge id=":B1_10" function="internal">
        <lane id=":B1_10_0" index="0" speed="6.51" length="9.03" width="3.20" shape="204.80,189.60 205.15,192.05 206.20,193.80 207.95,194.85 210.40,195.20"/>
    </edge>
    <edge id=":B1_11" function="internal">
        <lane id=":B1_11_0" index="0" speed="13.89" length="20.80" width="3.20" shape="204.80,189.60 204.80,210.40"/>
        <lane id=":B1_11_1" index="1" speed="13.89" length="20.80" width="3.20" shape="201.60,189.60 201.60,210.40"/>
    </edge>
    <edge id=":B1_13" function="internal">
        <lane id=":B1_13_0" index="0" speed="9.26" length="5.01" width="3.20" shape="201.60,189.60 200.89,194.56"/>
    </edge>
    <edge id=":B1_14" function="internal">
        <lane id=":B1_14_0" index="0" speed="3.65" length="1.44" width="3.20" shape="201.60,189.60 200.80,190.80"/>
    </edge>
    <edge id=":B1_24" function="internal">
        <lane id=":B1_24_0" index="0" speed="9.26" length="14.34" width="3.20" shape="200.89,194.56 200.85,194.85 198.60,198.60 194.85,200.85 189.60,201.60"/>
    </edge>
    <edge id=":B1_25" function="internal">
        <lane id=":B1_25_0" index="0" speed="3.65" length="3.23" width="3.20" shape="200.80,190.80 200.00,191.20 199.20,190.80 198.40,189.60"/>
    </edge>
    <edge id=":B1_15" function="internal">
        <lane id=":B1_15_0" index="0" speed="6.51" length="9.03" width="3.20" shape="189.60,195.20 192.05,194.85 193.80,193.80 194.85,192.05 195.20,189.60"/>
    </edge>
    <edge id=":B1_16" function="internal">
        <lane id=":B1_16_0" index="0" speed="13.89" length="20.80" width="3.20" shape="189.60,195.20 210.40,195.20"/>
        <lane id=":B1_16_1" index="1" speed="13.89" length="20.80" width="3.20" shape="189.60,198.40 210.40,198.40"/>
    </edge>
    <edge id=":B1_18" function="internal">
        <lane id=":B1_18_0" index="0" speed="9.26" length="5.01" width="3.20" shape="189.60,198.40 194.56,199.11"/>
    </edge>
    <edge id=":B1_19" function="internal">
        <lane id=":B1_19_0" index="0" speed="3.65" length="1.44" width="3.20" shape="189.60,198.40 190.80,199.20"/>
    </edge>
    <edge id=":B1_26" function="internal">
        <lane id=":B1_26_0" index="0" speed="9.26" length="14.34" width="3.20" shape="194.56,199.11 194.85,199.15 198.60,201.40 200.85,205.15 201.60,210.40"/>
    </edge>
    <edge id=":B1_27" function="internal">
        <lane id=":B1_27_0" index="0" speed="3.65" length="3.23" width="3.20" shape="190.80,199.20 191.20,200.00 190.80,200.80 189.60,201.60"/>
    </edge>
    <edge id=":B2_0" function="internal">
        <lane id=":B2_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="195.20,310.40 194.85,307.95 193.80,306.20 192.05,305.15 189.60,304.80"/>
    </edge>
    <edge id=":B2_1" function="internal">
        <lane id=":B2_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="195.20,310.40 195.20,289.60"/>
        <lane id=":B2_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="198.40,310.40 198.40,289.60"/>
    </edge>
    <edge id=":B2_3" function="internal">
        <lane id=":B2_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="198.40,310.40 199.11,305.44"/>
    </edge>
    <edge id=":B2_4" function="internal">
        <lane id=":B2_4_0" index="0" speed="3.65" length="1.44" width="3.20" shape="198.40,310.40 199.20,309.20"/>
    </edge>
    <edge id=":B2_20" function="internal">
        <lane id=":B2_20_0" index="0" speed="9.26" length="14.34" width="3.20" shape="199.11,305.44 199.15,305.15 201.40,301.40 205.15,299.15 210.40,298.40"/>
    </edge>
    <edge id=":B2_21" function="internal">
        <lane id=":B2_21_0" index="0" speed="3.65" length="3.23" width="3.20" shape="199.20,309.20 200.00,308.80 200.80,309.20 201.60,310.40"/>
    </edge>
    <edge id=":B2_5" function="internal">
        <lane id=":B2_5_0" index="0" speed="6.51" length="9.03" width="3.20" shape="210.40,304.80 207.95,305.15 206.20,306.20 205.15,307.95 204.80,310.40"/>
    </edge>
    <edge id=":B2_6" function="internal">
        <lane id=":B2_6_0" index="0" speed="13.89" length="20.80" width="3.20" shape="210.40,304.80 189.60,304.80"/>
        <lane id=":B2_6_1" index="1" speed="13.89" length="20.80" width="3.20" shape="210.40,301.60 189.60,301.60"/>
    </edge>
    <edge id=":B2_8" function="internal">
        <lane id=":B2_8_0" index="0" speed="9.26" length="5.01" width="3.20" shape="210.40,301.60 205.44,300.89"/>
    </edge>
    <edge id=":B2_9" function="internal">
        <lane id=":B2_9_0" index="0" speed="3.65" length="1.44" width="3.20" shape="210.40,301.60 209.20,300.80"/>
    </edge>
    <edge id=":B2_22" function="internal">
        <lane id=":B2_22_0" index="0" speed="9.26" length="14.34" width="3.20" shape="205.44,300.89 205.15,300.85 201.40,298.60 199.15,294.85 198.40,289.60"/>
    </edge>
    <edge id=":B2_23" function="internal">
        <lane id=":B2_23_0" index="0" speed="3.65" length="3.23" width="3.20" shape="209.20,300.80 208.80,300.00 209.20,299.20 210.40,298.40"/>
    </edge>
    <edge id=":B2_10" function="internal">
        <lane id=":B2_10_0" index="0" speed="6.51" length="9.03" width="3.20" shape="204.80,289.60 205.15,292.05 206.20,293.80 207.95,294.85 210.40,295.20"/>
    </edge>
    <edge id=":B2_11" function="internal">
        <lane id=":B2_11_0" index="0" speed="13.89" length="20.80" width="3.20" shape="204.80,289.60 204.80,310.40"/>
        <lane id=":B2_11_1" index="1" speed="13.89" length="20.80" width="3.20" shape="201.60,289.60 201.60,310.40"/>
    </edge>
    <edge id=":B2_13" function="internal">
        <lane id=":B2_13_0" index="0" speed="9.26" length="5.01" width="3.20" shape="201.60,289.60 200.89,294.56"/>
    </edge>
    <edge id=":B2_14" function="internal">
        <lane id=":B2_14_0" index="0" speed="3.65" length="1.44" width="3.20" shape="201.60,289.60 200.80,290.80"/>
    </edge>
    <edge id=":B2_24" function="internal">
        <lane id=":B2_24_0" index="0" speed="9.26" length="14.34" width="3.20" shape="200.89,294.56 200.85,294.85 198.60,298.60 194.85,300.85 189.60,301.60"/>
    </edge>
    <edge id=":B2_25" function="internal">
        <lane id=":B2_25_0" index="0" speed="3.65" length="3.23" width="3.20" shape="200.80,290.80 200.00,291.20 199.20,290.80 198.40,289.60"/>
    </edge>
    <edge id=":B2_15" function="internal">
        <lane id=":B2_15_0" index="0" speed="6.51" length="9.03" width="3.20" shape="189.60,295.20 192.05,294.85 193.80,293.80 194.85,292.05 195.20,289.60"/>
    </edge>
    <edge id=":B2_16" function="internal">
        <lane id=":B2_16_0" index="0" speed="13.89" length="20.80" width="3.20" shape="189.60,295.20 210.40,295.20"/>
        <lane id=":B2_16_1" index="1" speed="13.89" length="20.80" width="3.20" shape="189.60,298.40 210.40,298.40"/>
    </edge>
    <edge id=":B2_18" function="internal">
        <lane id=":B2_18_0" index="0" speed="9.26" length="5.01" width="3.20" shape="189.60,298.40 194.56,299.11"/>
    </edge>
    <edge id=":B2_19" function="internal">
        <lane id=":B2_19_0" index="0" speed="3.65" length="1.44" width="3.20" shape="189.60,298.40 190.80,299.20"/>
    </edge>
    <edge id=":B2_26" function="internal">
        <lane id=":B2_26_0" index="0" speed="9.26" length="14.34" width="3.20" shape="194.56,299.11 194.85,299.15 198.60,301.40 200.85,305.15 201.60,310.40"/>
    </edge>
    <edge id=":B2_27" function="internal">
        <lane id=":B2_27_0" index="0" speed="3.65" length="3.23" width="3.20" shape="190.80,299.20 191.20,300.00 190.80,300.80 189.60,301.60"/>
    </edge>
    <edge id=":B3_0" function="internal">
        <lane id=":B3_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="195.20,410.40 194.85,407.95 193.80,406.20 192.05,405.15 189.60,404.80"/>
    </edge>
    <edge id=":B3_1" function="internal">
        <lane id=":B3_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="195.20,410.40 195.20,389.60"/>
        <lane id=":B3_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="198.40,410.40 198.40,389.60"/>
    </edge>
    <edge id=":B3_3" function="internal">
        <lane id=":B3_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="198.40,410.40 199.11,405.44"/>
    </edge>
    <edge id=":B3_4" function="internal">
        <lane id=":B3_4_0" index="0" speed="3.65" length="1.44" width="3.20" shape="198.40,410.40 199.20,409.20"/>
    </edge>
    <edge id=":B3_20" function="internal">
        <lane id=":B3_20_0" index="0" speed="9.26" length="14.34" width="3.20" shape="199.11,405.44 199.15,405.15 201.40,401.40 205.15,399.15 210.40,398.40"/>
    </edge>
    <edge id=":B3_21" function="internal">
        <lane id=":B3_21_0" index="0" speed="3.65" length="3.23" width="3.20" shape="199.20,409.20 200.00,408.80 200.80,409.20 201.60,410.40"/>
    </edge>
    <edge id=":B3_5" function="internal">
        <lane id=":B3_5_0" index="0" speed="6.51" length="9.03" width="3.20" shape="210.40,404.80 207.95,405.15 206.20,406.20 205.15,407.95 204.80,410.40"/>
    </edge>
    <edge id=":B3_6" function="internal">
        <lane id=":B3_6_0" index="0" speed="13.89" length="20.80" width="3.20" shape="210.40,404.80 189.60,404.80"/>
        <lane id=":B3_6_1" index="1" speed="13.89" length="20.80" width="3.20" shape="210.40,401.60 189.60,401.60"/>
    </edge>
    <edge id=":B3_8" function="internal">
        <lane id=":B3_8_0" index="0" speed="9.26" length="5.01" width="3.20" shape="210.40,401.60 205.44,400.89"/>
    </edge>
    <edge id=":B3_9" function="internal">
        <lane id=":B3_9_0" index="0" speed="3.65" length="1.44" width="3.20" shape="210.40,401.60 209.20,400.80"/>
    </edge>
    <edge id=":B3_22" function="internal">
        <lane id=":B3_22_0" index="0" speed="9.26" length="14.34" width="3.20" shape="205.44,400.89 205.15,400.85 201.40,398.60 199.15,394.85 198.40,389.60"/>
    </edge>
    <edge id=":B3_23" function="internal">
        <lane id=":B3_23_0" index="0" speed="3.65" length="3.23" width="3.20" shape="209.20,400.80 208.80,400.00 209.20,399.20 210.40,398.40"/>
    </edge>
    <edge id=":B3_10" function="internal">
        <lane id=":B3_10_0" index="0" speed="6.51" length="9.03" width="3.20" shape="204.80,389.60 205.15,392.05 206.20,393.80 207.95,394.85 210.40,395.20"/>
    </edge>
    <edge id=":B3_11" function="internal">
        <lane id=":B3_11_0" index="0" speed="13.89" length="20.80" width="3.20" shape="204.80,389.60 204.80,410.40"/>
        <lane id=":B3_11_1" index="1" speed="13.89" length="20.80" width="3.20" shape="201.60,389.60 201.60,410.40"/>
    </edge>
    <edge id=":B3_13" function="internal">
        <lane id=":B3_13_0" index="0" speed="9.26" length="5.01" width="3.20" shape="201.60,389.60 200.89,394.56"/>
    </edge>
    <edge id=":B3_14" function="internal">
        <lane id=":B3_14_0" index="0" speed="3.65" length="1.44" width="3.20" shape="201.60,389.60 200.80,390.80"/>
    </edge>
    <edge id=":B3_24" function="internal">
        <lane id=":B3_24_0" index="0" speed="9.26" length="14.34" width="3.20" shape="200.89,394.56 200.85,394.85 198.60,398.60 194.85,400.85 189.60,401.60"/>
    </edge>
    <edge id=":B3_25" function="internal">
        <lane id=":B3_25_0" index="0" speed="3.65" length="3.23" width="3.20" shape="200.80,390.80 200.00,391.20 199.20,390.80 198.40,389.60"/>
    </edge>
    <edge id=":B3_15" function="internal">
        <lane id=":B3_15_0" index="0" speed="6.51" length="9.03" width="3.20" shape="189.60,395.20 192.05,394.85 193.80,393.80 194.85,392.05 195.20,389.60"/>
    </edge>
    <edge id=":B3_16" function="internal">
        <lane id=":B3_16_0" index="0" speed="13.89" length="20.80" width="3.20" shape="189.60,395.20 210.40,395.20"/>
        <lane id=":B3_16_1" index="1" speed="13.89" length="20.80" width="3.20" shape="189.60,398.40 210.40,398.40"/>
    </edge>
    <edge id=":B3_18" function="internal">
        <lane id=":B3_18_0" index="0" speed="9.26" length="5.01" width="3.20" shape="189.60,398.40 194.56,399.11"/>
    </edge>
    <edge id=":B3_19" function="internal">
        <lane id=":B3_19_0" index="0" speed="3.65" length="1.44" width="3.20" shape="189.60,398.40 190.80,399.20"/>
    </edge>
    <edge id=":B3_26" function="internal">
        <lane id=":B3_26_0" index="0" speed="9.26" length="14.34" width="3.20" shape="194.56,399.11 194.85,399.15 198.60,401.40 200.85,405.15 201.60,410.40"/>
    </edge>
    <edge id=":B3_27" function="internal">
        <lane id=":B3_27_0" index="0" speed="3.65" length="3.23" width="3.20" shape="190.80,399.20 191.20,400.00 190.80,400.80 189.60,401.60"/>
    </edge>
    <edge id=":B4_0" function="internal">
        <lane id=":B4_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="195.20,510.40 194.85,507.95 193.80,506.20 192.05,505.15 189.60,504.80"/>
    </edge>
    <edge id=":B4_1" function="internal">
        <lane id=":B4_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="195.20,510.40 195.20,489.60"/>
        <lane id=":B4_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="198.40,510.40 198.40,489.60"/>
    </edge>
    <edge id=":B4_3" function="internal">
        <lane id=":B4_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="198.40,510.40 199.11,505.44"/>
    </edge>
    <edge id=":B4_4" function="internal">
        <lane id=":B4_4_0" index="0" speed="3.65" length="1.44" width="3.20" shape="198.40,510.40 199.20,509.20"/>
    </edge>
    <edge id=":B4_20" function="internal">
        <lane id=":B4_20_0" index="0" speed="9.26" length="14.34" width="3.20" shape="199.11,505.44 199.15,505.15 201.40,501.40 205.15,499.15 210.40,498.40"/>
    </edge>
    <edge id=":B4_21" function="internal">
        <lane id=":B4_21_0" index="0" speed="3.65" length="3.23" width="3.20" shape="199.20,509.20 200.00,508.80 200.80,509.20 201.60,510.40"/>
    </edge>
    <edge id=":B4_5" function="internal">
        <lane id=":B4_5_0" index="0" speed="6.51" length="9.03" width="3.20" shape="210.40,504.80 207.95,505.15 206.20,506.20 205.15,507.95 204.80,510.40"/>
    </edge>
    <edge id=":B4_6" function="internal">
        <lane id=":B4_6_0" index="0" speed="13.89" length="20.80" width="3.20" shape="210.40,504.80 189.60,504.80"/>
        <lane id=":B4_6_1" index="1" speed="13.89" length="20.80" width="3.20" shape="210.40,501.60 189.60,501.60"/>
    </edge>
    <edge id=":B4_8" function="internal">
        <lane id=":B4_8_0" index="0" speed="9.26" length="5.01" width="3.20" shape="210.40,501.60 205.44,500.89"/>
    </edge>
    <edge id=":B4_9" function="internal">
        <lane id=":B4_9_0" index="0" speed="3.65" length="1.44" width="3.20" shape="210.40,501.60 209.20,500.80"/>
    </edge>
    <edge id=":B4_22" function="internal">
        <lane id=":B4_22_0" index="0" speed="9.26" length="14.34" width="3.20" shape="205.44,500.89 205.15,500.85 201.40,498.60 199.15,494.85 198.40,489.60"/>
    </edge>
    <edge id=":B4_23" function="internal">
        <lane id=":B4_23_0" index="0" speed="3.65" length="3.23" width="3.20" shape="209.20,500.80 208.80,500.00 209.20,499.20 210.40,498.40"/>
    </edge>
    <edge id=":B4_10" function="internal">
        <lane id=":B4_10_0" index="0" speed="6.51" length="9.03" width="3.20" shape="204.80,489.60 205.15,492.05 206.20,493.80 207.95,494.85 210.40,495.20"/>
    </edge>
    <edge id=":B4_11" function="internal">
        <lane id=":B4_11_0" index="0" speed="13.89" length="20.80" width="3.20" shape="204.80,489.60 204.80,510.40"/>
        <lane id=":B4_11_1" index="1" speed="13.89" length="20.80" width="3.20" shape="201.60,489.60 201.60,510.40"/>
    </edge>
    <edge id=":B4_13" function="internal">
        <lane id=":B4_13_0" index="0" speed="9.26" length="5.01" width="3.20" shape="201.60,489.60 200.89,494.56"/>
    </edge>
    <edge id=":B4_14" function="internal">
        <lane id=":B4_14_0" index="0" speed="3.65" length="1.44" width="3.20" shape="201.60,489.60 200.80,490.80"/>
    </edge>
    <edge id=":B4_24" function="internal">
        <lane id=":B4_24_0" index="0" speed="9.26" length="14.34" width="3.20" shape="200.89,494.56 200.85,494.85 198.60,498.60 194.85,500.85 189.60,501.60"/>
    </edge>
    <edge id=":B4_25" function="internal">
        <lane id=":B4_25_0" index="0" speed="3.65" length="3.23" width="3.20" shape="200.80,490.80 200.00,491.20 199.20,490.80 198.40,489.60"/>
    </edge>
    <edge id=":B4_15" function="internal">
        <lane id=":B4_15_0" index="0" speed="6.51" length="9.03" width="3.20" shape="189.60,495.20 192.05,494.85 193.80,493.80 194.85,492.05 195.20,489.60"/>
    </edge>
    <edge id=":B4_16" function="internal">
        <lane id=":B4_16_0" index="0" speed="13.89" length="20.80" width="3.20" shape="189.60,495.20 210.40,495.20"/>
        <lane id=":B4_16_1" index="1" speed="13.89" length="20.80" width="3.20" shape="189.60,498.40 210.40,498.40"/>
    </edge>
    <edge id=":B4_18" function="internal">
        <lane id=":B4_18_0" index="0" speed="9.26" length="5.01" width="3.20" shape="189.60,498.40 194.56,499.11"/>
    </edge>
    <edge id=":B4_19" function="internal">
        <lane id=":B4_19_0" index="0" speed="3.65" length="1.44" width="3.20" shape="189.60,498.40 190.80,499.20"/>
    </edge>
    <edge id=":B4_26" function="internal">
        <lane id=":B4_26_0" index="0" speed="9.26" length="14.34" width="3.20" shape="194.56,499.11 194.85,499.15 198.60,501.40 200.85,505.15 201.60,510.40"/>
    </edge>
    <edge id=":B4_27" function="internal">
        <lane id=":B4_27_0" index="0" speed="3.65" length="3.23" width="3.20" shape="190.80,499.20 191.20,500.00 190.80,500.80 189.60,501.60"/>
    </edge>
    <edge id=":C0_0" function="internal">
        <lane id=":C0_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="295.20,110.40 294.85,107.95 293.80,106.20 292.05,105.15 289.60,104.80"/>
    </edge>
    <edge id=":C0_1" function="internal">
        <lane id=":C0_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="295.20,110.40 295.20,89.60"/>
        <lane id=":C0_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="298.40,110.40 298.40,89.60"/>
    </edge>
    <edge id=":C0_3" function="internal">
        <lane id=":C0_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="298.40,110.40 299.11,105.44"/>
    </edge>
    <edge id=":C0_4" function="internal">
        <lane id=":C0_4_0" index="0" speed="3.65" length="1.44" width="3.20" shape="298.40,110.40 299.20,109.20"/>
    </edge>
    <edge id=":C0_20" function="internal">
        <lane id=":C0_20_0" index="0" speed="9.26" length="14.34" width="3.20" shape="299.11,105.44 299.15,105.15 301.40,101.40 305.15,99.15 310.40,98.40"/>
    </edge>
    <edge id=":C0_21" function="internal">
        <lane id=":C0_21_0" index="0" speed="3.65" length="3.23" width="3.20" shape="299.20,109.20 300.00,108.80 300.80,109.20 301.60,110.40"/>
    </edge>
    <edge id=":C0_5" function="internal">
        <lane id=":C0_5_0" index="0" speed="6.51" length="9.03" width="3.20" shape="310.40,104.80 307.95,105.15 306.20,106.20 305.15,107.95 304.80,110.40"/>
    </edge>
    <edge id=":C0_6" function="internal">
        <lane id=":C0_6_0" index="0" speed="13.89" length="20.80" width="3.20" shape="310.40,104.80 289.60,104.80"/>
        <lane id=":C0_6_1" index="1" speed="13.89" length="20.80" width="3.20" shape="310.40,101.60 289.60,101.60"/>
    </edge>
    <edge id=":C0_8" function="internal">
        <lane id=":C0_8_0" index="0" speed="9.26" length="5.01" width="3.20" shape="310.40,101.60 305.44,100.89"/>
    </edge>
    <edge id=":C0_9" function="internal">
        <lane id=":C0_9_0" index="0" speed="3.65" length="1.44" width="3.20" shape="310.40,101.60 309.20,100.80"/>
    </edge>
    <edge id=":C0_22" function="internal">
        <lane id=":C0_22_0" index="0" speed="9.26" length="14.34" width="3.20" shape="305.44,100.89 305.15,100.85 301.40,98.60 299.15,94.85 298.40,89.60"/>
    </edge>
    <edge id=":C0_23" function="internal">
        <lane id=":C0_23_0" index="0" speed="3.65" length="3.23" width="3.20" shape="309.20,100.80 308.80,100.00 309.20,99.20 310.40,98.40"/>
    </edge>
    <edge id=":C0_10" function="internal">
        <lane id=":C0_10_0" index="0" speed="6.51" length="9.03" width="3.20" shape="304.80,89.60 305.15,92.05 306.20,93.80 307.95,94.85 310.40,95.20"/>
    </edge>
    <edge id=":C0_11" function="internal">
        <lane id=":C0_11_0" index="0" speed="13.89" length="20.80" width="3.20" shape="304.80,89.60 304.80,110.40"/>
        <lane id=":C0_11_1" index="1" speed="13.89" length="20.80" width="3.20" shape="301.60,89.60 301.60,110.40"/>
    </edge>
    <edge id=":C0_13" function="internal">
        <lane id=":C0_13_0" index="0" speed="9.26" length="5.01" width="3.20" shape="301.60,89.60 300.89,94.56"/>
    </edge>
    <edge id=":C0_14" function="internal">
        <lane id=":C0_14_0" index="0" speed="3.65" length="1.44" width="3.20" shape="301.60,89.60 300.80,90.80"/>
    </edge>
    <edge id=":C0_24" function="internal">
        <lane id=":C0_24_0" index="0" speed="9.26" length="14.34" width="3.20" shape="300.89,94.56 300.85,94.85 298.60,98.60 294.85,100.85 289.60,101.60"/>
    </edge>
    <edge id=":C0_25" function="internal">
        <lane id=":C0_25_0" index="0" speed="3.65" length="3.23" width="3.20" shape="300.80,90.80 300.00,91.20 299.20,90.80 298.40,89.60"/>
    </edge>
    <edge id=":C0_15" function="internal">
        <lane id=":C0_15_0" index="0" speed="6.51" length="9.03" width="3.20" shape="289.60,95.20 292.05,94.85 293.80,93.80 294.85,92.05 295.20,89.60"/>
    </edge>
    <edge id=":C0_16" function="internal">
        <lane id=":C0_16_0" index="0" speed="13.89" length="20.80" width="3.20" shape="289.60,95.20 310.40,95.20"/>
        <lane id=":C0_16_1" index="1" speed="13.89" length="20.80" width="3.20" shape="289.60,98.40 310.40,98.40"/>
    </edge>
    <edge id=":C0_18" function="internal">
        <lane id=":C0_18_0" index="0" speed="9.26" length="5.01" width="3.20" shape="289.60,98.40 294.56,99.11"/>
    </edge>
    <edge id=":C0_19" function="internal">
        <lane id=":C0_19_0" index="0" speed="3.65" length="1.44" width="3.20" shape="289.60,98.40 290.80,99.20"/>
    </edge>
    <edge id=":C0_26" function="internal">
        <lane id=":C0_26_0" index="0" speed="9.26" length="14.34" width="3.20" shape="294.56,99.11 294.85,99.15 298.60,101.40 300.85,105.15 301.60,110.40"/>
    </edge>
    <edge id=":C0_27" function="internal">
        <lane id=":C0_27_0" index="0" speed="3.65" length="3.23" width="3.20" shape="290.80,99.20 291.20,100.00 290.80,100.80 289.60,101.60"/>
    </edge>
    <edge id=":C1_0" function="internal">
        <lane id=":C1_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="295.20,210.40 294.85,207.95 293.80,206.20 292.05,205.15 289.60,204.80"/>
    </edge>
    <edge id=":C1_1" function="internal">
        <lane id=":C1_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="295.20,210.40 295.20,189.60"/>
        <lane id=":C1_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="298.40,210.40 298.40,189.60"/>
    </edge>
    <edge id=":C1_3" function="internal">
        <lane id=":C1_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="298.40,210.40 299.11,205.44"/>
    </edge>
    <edge id=":C1_4" function="internal">
        <lane id=":C1_4_0" index="0" speed="3.65" length="1.44" width="3.20" shape="298.40,210.40 299.20,209.20"/>
    </edge>
    <edge id=":C1_20" function="internal">
        <lane id=":C1_20_0" index="0" speed="9.26" length="14.34" width="3.20" shape="299.11,205.44 299.15,205.15 301.40,201.40 305.15,199.15 310.40,198.40"/>
    </edge>
    <edge id=":C1_21" function="internal">
        <lane id=":C1_21_0" index="0" speed="3.65" length="3.23" width="3.20" shape="299.20,209.20 300.00,208.80 300.80,209.20 301.60,210.40"/>
    </edge>
    <edge id=":C1_5" function="internal">
        <lane id=":C1_5_0" index="0" speed="6.51" length="9.03" width="3.20" shape="310.40,204.80 307.95,205.15 306.20,206.20 305.15,207.95 304.80,210.40"/>
    </edge>
    <edge id=":C1_6" function="internal">
        <lane id=":C1_6_0" index="0" speed="13.89" length="20.80" width="3.20" shape="310.40,204.80 289.60,204.80"/>
        <lane id=":C1_6_1" index="1" speed="13.89" length="20.80" width="3.20" shape="310.40,201.60 289.60,201.60"/>
    </edge>
    <edge id=":C1_8" function="internal">
        <lane id=":C1_8_0" index="0" speed="9.26" length="5.01" width="3.20" shape="310.40,201.60 305.44,200.89"/>
    </edge>
    <edge id=":C1_9" function="internal">
        <lane id=":C1_9_0" index="0" speed="3.65" length="1.44" width="3.20" shape="310.40,201.60 309.20,200.80"/>
    </edge>
    <edge id=":C1_22" function="internal">
        <lane id=":C1_22_0" index="0" speed="9.26" length="14.34" width="3.20" shape="305.44,200.89 305.15,200.85 301.40,198.60 299.15,194.85 298.40,189.60"/>
    </edge>
    <edge id=":C1_23" function="internal">
        <lane id=":C1_23_0" index="0" speed="3.65" length="3.23" width="3.20" shape="309.20,200.80 308.80,200.00 309.20,199.20 310.40,198.40"/>
    </edge>
    <edge id=":C1_10" function="internal">
        <lane id=":C1_10_0" index="0" speed="6.51" length="9.03" width="3.20" shape="304.80,189.60 305.15,192.05 306.20,193.80 307.95,194.85 310.40,195.20"/>
    </edge>
    <edge id=":C1_11" function="internal">
        <lane id=":C1_11_0" index="0" speed="13.89" length="20.80" width="3.20" shape="304.80,189.60 304.80,210.40"/>
        <lane id=":C1_11_1" index="1" speed="13.89" length="20.80" width="3.20" shape="301.60,189.60 301.60,210.40"/>
    </edge>
    <edge id=":C1_13" function="internal">
        <lane id=":C1_13_0" index="0" speed="9.26" length="5.01" width="3.20" shape="301.60,189.60 300.89,194.56"/>
    </edge>
    <edge id=":C1_14" function="internal">
        <lane id=":C1_14_0" index="0" speed="3.65" length="1.44" width="3.20" shape="301.60,189.60 300.80,190.80"/>
    </edge>
    <edge id=":C1_24" function="internal">
        <lane id=":C1_24_0" index="0" speed="9.26" length="14.34" width="3.20" shape="300.89,194.56 300.85,194.85 298.60,198.60 294.85,200.85 289.60,201.60"/>
    </edge>
    <edge id=":C1_25" function="internal">
        <lane id=":C1_25_0" index="0" speed="3.65" length="3.23" width="3.20" shape="300.80,190.80 300.00,191.20 299.20,190.80 298.40,189.60"/>
    </edge>
    <edge id=":C1_15" function="internal">
        <lane id=":C1_15_0" index="0" speed="6.51" length="9.03" width="3.20" shape="289.60,195.20 292.05,194.85 293.80,193.80 294.85,192.05 295.20,189.60"/>
    </edge>
    <edge id=":C1_16" function="internal">
        <lane id=":C1_16_0" index="0" speed="13.89" length="20.80" width="3.20" shape="289.60,195.20 310.40,195.20"/>
        <lane id=":C1_16_1" index="1" speed="13.89" length="20.80" width="3.20" shape="289.60,198.40 310.40,198.40"/>
    </edge>
    <edge id=":C1_18" function="internal">
        <lane id=":C1_18_0" index="0" speed="9.26" length="5.01" width="3.20" shape="289.60,198.40 294.56,199.11"/>
    </edge>
    <edge id=":C1_19" function="internal">
        <lane id=":C1_19_0" index="0" speed="3.65" length="1.44" width="3.20" shape="289.60,198.40 290.80,199.20"/>
    </edge>
    <edge id=":C1_26" function="internal">
        <lane id=":C1_26_0" index="0" speed="9.26" length="14.34" width="3.20" shape="294.56,199.11 294.85,199.15 298.60,201.40 300.85,205.15 301.60,210.40"/>
    </edge>
    <edge id=":C1_27" function="internal">
        <lane id=":C1_27_0" index="0" speed="3.65" length="3.23" width="3.20" shape="290.80,199.20 291.20,200.00 290.80,200.80 289.60,201.60"/>
    </edge>
    <edge id=":C2_0" function="internal">
        <lane id=":C2_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="295.20,310.40 294.85,307.95 293.80,306.20 292.05,305.15 289.60,304.80"/>
    </edge>
    <edge id=":C2_1" function="internal">
        <lane id=":C2_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="295.20,310.40 295.20,289.60"/>
        <lane id=":C2_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="298.40,310.40 298.40,289.60"/>
    </edge>
    <edge id=":C2_3" function="internal">
        <lane id=":C2_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="298.40,310.40 299.11,305.44"/>
    </edge>
    <edge id=":C2_4" function="internal">
        <lane id=":C2_4_0" index="0" speed="3.65" length="1.44" width="3.20" shape="298.40,310.40 299.20,309.20"/>
    </edge>
    <edge id=":C2_20" function="internal">
        <lane id=":C2_20_0" index="0" speed="9.26" length="14.34" width="3.20" shape="299.11,305.44 299.15,305.15 301.40,301.40 305.15,299.15 310.40,298.40"/>
    </edge>
    <edge id=":C2_21" function="internal">
        <lane id=":C2_21_0" index="0" speed="3.65" length="3.23" width="3.20" shape="299.20,309.20 300.00,308.80 300.80,309.20 301.60,310.40"/>
    </edge>
    <edge id=":C2_5" function="internal">
        <lane id=":C2_5_0" index="0" speed="6.51" length="9.03" width="3.20" shape="310.40,304.80 307.95,305.15 306.20,306.20 305.15,307.95 304.80,310.40"/>
    </edge>
    <edge id=":C2_6" function="internal">
        <lane id=":C2_6_0" index="0" speed="13.89" length="20.80" width="3.20" shape="310.40,304.80 289.60,304.80"/>
        <lane id=":C2_6_1" index="1" speed="13.89" length="20.80" width="3.20" shape="310.40,301.60 289.60,301.60"/>
    </edge>
    <edge id=":C2_8" function="internal">
        <lane id=":C2_8_0" index="0" speed="9.26" length="5.01" width="3.20" shape="310.40,301.60 305.44,300.89"/>
    </edge>
    <edge id=":C2_9" function="internal">
        <lane id=":C2_9_0" index="0" speed="3.65" length="1.44" width="3.20" shape="310.40,301.60 309.20,300.80"/>
    </edge>
    <edge id=":C2_22" function="internal">
        <lane id=":C2_22_0" index="0" speed="9.26" length="14.34" width="3.20" shape="305.44,300.89 305.15,300.85 301.40,298.60 299.15,294.85 298.40,289.60"/>
    </edge>
    <edge id=":C2_23" function="internal">
        <lane id=":C2_23_0" index="0" speed="3.65" length="3.23" width="3.20" shape="309.20,300.80 308.80,300.00 309.20,299.20 310.40,298.40"/>
    </edge>
    <edge id=":C2_10" function="internal">
        <lane id=":C2_10_0" index="0" speed="6.51" length="9.03" width="3.20" shape="304.80,289.60 305.15,292.05 306.20,293.80 307.95,294.85 310.40,295.20"/>
    </edge>
    <edge id=":C2_11" function="internal">
        <lane id=":C2_11_0" index="0" speed="13.89" length="20.80" width="3.20" shape="304.80,289.60 304.80,310.40"/>
        <lane id=":C2_11_1" index="1" speed="13.89" length="20.80" width="3.20" shape="301.60,289.60 301.60,310.40"/>
    </edge>
    <edge id=":C2_13" function="internal">
        <lane id=":C2_13_0" index="0" speed="9.26" length="5.01" width="3.20" shape="301.60,289.60 300.89,294.56"/>
    </edge>
    <edge id=":C2_14" function="internal">
        <lane id=":C2_14_0" index="0" speed="3.65" length="1.44" width="3.20" shape="301.60,289.60 300.80,290.80"/>
    </edge>
    <edge id=":C2_24" function="internal">
        <lane id=":C2_24_0" index="0" speed="9.26" length="14.34" width="3.20" shape="300.89,294.56 300.85,294.85 298.60,298.60 294.85,300.85 289.60,301.60"/>
    </edge>
    <edge id=":C2_25" function="internal">
        <lane id=":C2_25_0" index="0" speed="3.65" length="3.23" width="3.20" shape="300.80,290.80 300.00,291.20 299.20,290.80 298.40,289.60"/>
    </edge>
    <edge id=":C2_15" function="internal">
        <lane id=":C2_15_0" index="0" speed="6.51" length="9.03" width="3.20" shape="289.60,295.20 292.05,294.85 293.80,293.80 294.85,292.05 295.20,289.60"/>
    </edge>
    <edge id=":C2_16" function="internal">
        <lane id=":C2_16_0" index="0" speed="13.89" length="20.80" width="3.20" shape="289.60,295.20 310.40,295.20"/>
        <lane id=":C2_16_1" index="1" speed="13.89" length="20.80" width="3.20" shape="289.60,298.40 310.40,298.40"/>
    </edge>
    <edge id=":C2_18" function="internal">
        <lane id=":C2_18_0" index="0" speed="9.26" length="5.01" width="3.20" shape="289.60,298.40 294.56,299.11"/>
    </edge>
    <edge id=":C2_19" function="internal">
        <lane id=":C2_19_0" index="0" speed="3.65" length="1.44" width="3.20" shape="289.60,298.40 290.80,299.20"/>
    </edge>
    <edge id=":C2_26" function="internal">
        <lane id=":C2_26_0" index="0" speed="9.26" length="14.34" width="3.20" shape="294.56,299.11 294.85,299.15 298.60,301.40 300.85,305.15 301.60,310.40"/>
    </edge>
    <edge id=":C2_27" function="internal">
        <lane id=":C2_27_0" index="0" speed="3.65" length="3.23" width="3.20" shape="290.80,299.20 291.20,300.00 290.80,300.80 289.60,301.60"/>
    </edge>
    <edge id=":C3_0" function="internal">
        <lane id=":C3_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="295.20,410.40 294.85,407.95 293.80,406.20 292.05,405.15 289.60,404.80"/>
    </edge>
    <edge id=":C3_1" function="internal">
        <lane id=":C3_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="295.20,410.40 295.20,389.60"/>
        <lane id=":C3_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="298.40,410.40 298.40,389.60"/>
    </edge>
    <edge id=":C3_3" function="internal">
        <lane id=":C3_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="298.40,410.40 299.11,405.44"/>
    </edge>
    <edge id=":C3_4" function="internal">
        <lane id=":C3_4_0" index="0" speed="3.65" length="1.44" width="3.20" shape="298.40,410.40 299.20,409.20"/>
    </edge>
    <edge id=":C3_20" function="internal">
        <lane id=":C3_20_0" index="0" speed="9.26" length="14.34" width="3.20" shape="299.11,405.44 299.15,405.15 301.40,401.40 305.15,399.15 310.40,398.40"/>
    </edge>
    <edge id=":C3_21" function="internal">
        <lane id=":C3_21_0" index="0" speed="3.65" length="3.23" width="3.20" shape="299.20,409.20 300.00,408.80 300.80,409.20 301.60,410.40"/>
    </edge>
    <edge id=":C3_5" function="internal">
        <lane id=":C3_5_0" index="0" speed="6.51" length="9.03" width="3.20" shape="310.40,404.80 307.95,405.15 306.20,406.20 305.15,407.95 304.80,410.40"/>
    </edge>
    <edge id=":C3_6" function="internal">
        <lane id=":C3_6_0" index="0" speed="13.89" length="20.80" width="3.20" shape="310.40,404.80 289.60,404.80"/>
        <lane id=":C3_6_1" index="1" speed="13.89" length="20.80" width="3.20" shape="310.40,401.60 289.60,401.60"/>
    </edge>
    <edge id=":C3_8" function="internal">
        <lane id=":C3_8_0" index="0" speed="9.26" length="5.01" width="3.20" shape="310.40,401.60 305.44,400.89"/>
    </edge>
    <edge id=":C3_9" function="internal">
        <lane id=":C3_9_0" index="0" speed="3.65" length="1.44" width="3.20" shape="310.40,401.60 309.20,400.80"/>
    </edge>
    <edge id=":C3_22" function="internal">
        <lane id=":C3_22_0" index="0" speed="9.26" length="14.34" width="3.20" shape="305.44,400.89 305.15,400.85 301.40,398.60 299.15,394.85 298.40,389.60"/>
    </edge>
    <edge id=":C3_23" function="internal">
        <lane id=":C3_23_0" index="0" speed="3.65" length="3.23" width="3.20" shape="309.20,400.80 308.80,400.00 309.20,399.20 310.40,398.40"/>
    </edge>
    <edge id=":C3_10" function="internal">
        <lane id=":C3_10_0" index="0" speed="6.51" length="9.03" width="3.20" shape="304.80,389.60 305.15,392.05 306.20,393.80 307.95,394.85 310.40,395.20"/>
    </edge>
    <edge id=":C3_11" function="internal">
        <lane id=":C3_11_0" index="0" speed="13.89" length="20.80" width="3.20" shape="304.80,389.60 304.80,410.40"/>
        <lane id=":C3_11_1" index="1" speed="13.89" length="20.80" width="3.20" shape="301.60,389.60 301.60,410.40"/>
    </edge>
    <edge id=":C3_13" function="internal">
        <lane id=":C3_13_0" index="0" speed="9.26" length="5.01" width="3.20" shape="301.60,389.60 300.89,394.56"/>
    </edge>
    <edge id=":C3_14" function="internal">
        <lane id=":C3_14_0" index="0" speed="3.65" length="1.44" width="3.20" shape="301.60,389.60 300.80,390.80"/>
    </edge>
    <edge id=":C3_24" function="internal">
        <lane id=":C3_24_0" index="0" speed="9.26" length="14.34" width="3.20" shape="300.89,394.56 300.85,394.85 298.60,398.60 294.85,400.85 289.60,401.60"/>
    </edge>
    <edge id=":C3_25" function="internal">
        <lane id=":C3_25_0" index="0" speed="3.65" length="3.23" width="3.20" shape="300.80,390.80 300.00,391.20 299.20,390.80 298.40,389.60"/>
    </edge>
    <edge id=":C3_15" function="internal">
        <lane id=":C3_15_0" index="0" speed="6.51" length="9.03" width="3.20" shape="289.60,395.20 292.05,394.85 293.80,393.80 294.85,392.05 295.20,389.60"/>
    </edge>
    <edge id=":C3_16" function="internal">
        <lane id=":C3_16_0" index="0" speed="13.89" length="20.80" width="3.20" shape="289.60,395.20 310.40,395.20"/>
        <lane id=":C3_16_1" index="1" speed="13.89" length="20.80" width="3.20" shape="289.60,398.40 310.40,398.40"/>
    </edge>
    <edge id=":C3_18" function="internal">
        <lane id=":C3_18_0" index="0" speed="9.26" length="5.01" width="3.20" shape="289.60,398.40 294.56,399.11"/>
    </edge>
    <edge id=":C3_19" function="internal">
        <lane id=":C3_19_0" index="0" speed="3.65" length="1.44" width="3.20" shape="289.60,398.40 290.80,399.20"/>
    </edge>
    <edge id=":C3_26" function="internal">
        <lane id=":C3_26_0" index="0" speed="9.26" length="14.34" width="3.20" shape="294.56,399.11 294.85,399.15 298.60,401.40 300.85,405.15 301.60,410.40"/>
    </edge>
    <edge id=":C3_27" function="internal">
        <lane id=":C3_27_0" index="0" speed="3.65" length="3.23" width="3.20" shape="290.80,399.20 291.20,400.00 290.80,400.80 289.60,401.60"/>
    </edge>
    <edge id=":C4_0" function="internal">
        <lane id=":C4_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="295.20,510.40 294.85,507.95 293.80,506.20 292.05,505.15 289.60,504.80"/>
    </edge>
    <edge id=":C4_1" function="internal">
        <lane id=":C4_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="295.20,510.40 295.20,489.60"/>
        <lane id=":C4_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="298.40,510.40 298.40,489.60"/>
    </edge>
    <edge id=":C4_3" function="internal">
        <lane id=":C4_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="298.40,510.40 299.11,505.44"/>
    </edge>
    <edge id=":C4_4" function="internal">
        <lane id=":C4_4_0" index="0" speed="3.65" length="1.44" width="3.20" shape="298.40,510.40 299.20,509.20"/>
    </edge>
    <edge id=":C4_20" function="internal">
        <lane id=":C4_20_0" index="0" speed="9.26" length="14.34" width="3.20" shape="299.11,505.44 299.15,505.15 301.40,501.40 305.15,499.15 310.40,498.40"/>
    </edge>
    <edge id=":C4_21" function="internal">
        <lane id=":C4_21_0" index="0" speed="3.65" length="3.23" width="3.20" shape="299.20,509.20 300.00,508.80 300.80,509.20 301.60,510.40"/>
    </edge>
    <edge id=":C4_5" function="internal">
        <lane id=":C4_5_0" index="0" speed="6.51" length="9.03" width="3.20" shape="310.40,504.80 307.95,505.15 306.20,506.20 305.15,507.95 304.80,510.40"/>
    </edge>
    <edge id=":C4_6" function="internal">
        <lane id=":C4_6_0" index="0" speed="13.89" length="20.80" width="3.20" shape="310.40,504.80 289.60,504.80"/>
        <lane id=":C4_6_1" index="1" speed="13.89" length="20.80" width="3.20" shape="310.40,501.60 289.60,501.60"/>
    </edge>
    <edge id=":C4_8" function="internal">
        <lane id=":C4_8_0" index="0" speed="9.26" length="5.01" width="3.20" shape="310.40,501.60 305.44,500.89"/>
    </edge>
    <edge id=":C4_9" function="internal">
        <lane id=":C4_9_0" index="0" speed="3.65" length="1.44" width="3.20" shape="310.40,501.60 309.20,500.80"/>
    </edge>
    <edge id=":C4_22" function="internal">
        <lane id=":C4_22_0" index="0" speed="9.26" length="14.34" width="3.20" shape="305.44,500.89 305.15,500.85 301.40,498.60 299.15,494.85 298.40,489.60"/>
    </edge>
    <edge id=":C4_23" function="internal">
        <lane id=":C4_23_0" index="0" speed="3.65" length="3.23" width="3.20" shape="309.20,500.80 308.80,500.00 309.20,499.20 310.40,498.40"/>
    </edge>
    <edge id=":C4_10" function="internal">
        <lane id=":C4_10_0" index="0" speed="6.51" length="9.03" width="3.20" shape="304.80,489.60 305.15,492.05 306.20,493.80 307.95,494.85 310.40,495.20"/>
    </edge>
    <edge id=":C4_11" function="internal">
        <lane id=":C4_11_0" index="0" speed="13.89" length="20.80" width="3.20" shape="304.80,489.60 304.80,510.40"/>
        <lane id=":C4_11_1" index="1" speed="13.89" length="20.80" width="3.20" shape="301.60,489.60 301.60,510.40"/>
    </edge>
    <edge id=":C4_13" function="internal">
        <lane id=":C4_13_0" index="0" speed="9.26" length="5.01" width="3.20" shape="301.60,489.60 300.89,494.56"/>
    </edge>
    <edge id=":C4_14" function="internal">
        <lane id=":C4_14_0" index="0" speed="3.65" length="1.44" width="3.20" shape="301.60,489.60 300.80,490.80"/>
    </edge>
    <edge id=":C4_24" function="internal">
        <lane id=":C4_24_0" index="0" speed="9.26" length="14.34" width="3.20" shape="300.89,494.56 300.85,494.85 298.60,498.60 294.85,500.85 289.60,501.60"/>
    </edge>
    <edge id=":C4_25" function="internal">
        <lane id=":C4_25_0" index="0" speed="3.65" length="3.23" width="3.20" shape="300.80,490.80 300.00,491.20 299.20,490.80 298.40,489.60"/>
    </edge>
    <edge id=":C4_15" function="internal">
        <lane id=":C4_15_0" index="0" speed="6.51" length="9.03" width="3.20" shape="289.60,495.20 292.05,494.85 293.80,493.80 294.85,492.05 295.20,489.60"/>
    </edge>
    <edge id=":C4_16" function="internal">
        <lane id=":C4_16_0" index="0" speed="13.89" length="20.80" width="3.20" shape="289.60,495.20 310.40,495.20"/>
        <lane id=":C4_16_1" index="1" speed="13.89" length="20.80" width="3.20" shape="289.60,498.40 310.40,498.40"/>
    </edge>
    <edge id=":C4_18" function="internal">
        <lane id=":C4_18_0" index="0" speed="9.26" length="5.01" width="3.20" shape="289.60,498.40 294.56,499.11"/>
    </edge>
    <edge id=":C4_19" function="internal">
        <lane id=":C4_19_0" index="0" speed="3.65" length="1.44" width="3.20" shape="289.60,498.40 290.80,499.20"/>
    </edge>
    <edge id=":C4_26" function="internal">
        <lane id=":C4_26_0" index="0" speed="9.26" length="14.34" width="3.20" shape="294.56,499.11 294.85,499.15 298.60,501.40 300.85,505.15 301.60,510.40"/>
    </edge>
    <edge id=":C4_27" function="internal">
        <lane id=":C4_27_0" index="0" speed="3.65" length="3.23" width="3.20" shape="290.80,499.20 291.20,500.00 290.80,500.80 289.60,501.60"/>
    </edge>
    <edge id=":D0_0" function="internal">
        <lane id=":D0_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="395.20,110.40 394.85,107.95 393.80,106.20 392.05,105.15 389.60,104.80"/>
    </edge>
    <edge id=":D0_1" function="internal">
        <lane id=":D0_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="395.20,110.40 395.20,89.60"/>
        <lane id=":D0_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="398.40,110.40 398.40,89.60"/>
    </edge>
    <edge id=":D0_3" function="internal">
        <lane id=":D0_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="398.40,110.40 399.11,105.44"/>
    </edge>
    <edge id=":D0_4" function="internal">
        <lane id=":D0_4_0" index="0" speed="3.65" length="1.44" width="3.20" shape="398.40,110.40 399.20,109.20"/>
    </edge>
    <edge id=":D0_20" function="internal">
        <lane id=":D0_20_0" index="0" speed="9.26" length="14.34" width="3.20" shape="399.11,105.44 399.15,105.15 401.40,101.40 405.15,99.15 410.40,98.40"/>
    </edge>
    <edge id=":D0_21" function="internal">
        <lane id=":D0_21_0" index="0" speed="3.65" length="3.23" width="3.20" shape="399.20,109.20 400.00,108.80 400.80,109.20 401.60,110.40"/>
    </edge>
    <edge id=":D0_5" function="internal">
        <lane id=":D0_5_0" index="0" speed="6.51" length="9.03" width="3.20" shape="410.40,104.80 407.95,105.15 406.20,106.20 405.15,107.95 404.80,110.40"/>
    </edge>
    <edge id=":D0_6" function="internal">
        <lane id=":D0_6_0" index="0" speed="13.89" length="20.80" width="3.20" shape="410.40,104.80 389.60,104.80"/>
        <lane id=":D0_6_1" index="1" speed="13.89" length="20.80" width="3.20" shape="410.40,101.60 389.60,101.60"/>
    </edge>
    <edge id=":D0_8" function="internal">
        <lane id=":D0_8_0" index="0" speed="9.26" length="5.01" width="3.20" shape="410.40,101.60 405.44,100.89"/>
    </edge>
    <edge id=":D0_9" function="internal">
        <lane id=":D0_9_0" index="0" speed="3.65" length="1.44" width="3.20" shape="410.40,101.60 409.20,100.80"/>
    </edge>
    <edge id=":D0_22" function="internal">
        <lane id=":D0_22_0" index="0" speed="9.26" length="14.34" width="3.20" shape="405.44,100.89 405.15,100.85 401.40,98.60 399.15,94.85 398.40,89.60"/>
    </edge>
    <edge id=":D0_23" function="internal">
        <lane id=":D0_23_0" index="0" speed="3.65" length="3.23" width="3.20" shape="409.20,100.80 408.80,100.00 409.20,99.20 410.40,98.40"/>
    </edge>
    <edge id=":D0_10" function="internal">
        <lane id=":D0_10_0" index="0" speed="6.51" length="9.03" width="3.20" shape="404.80,89.60 405.15,92.05 406.20,93.80 407.95,94.85 410.40,95.20"/>
    </edge>
    <edge id=":D0_11" function="internal">
        <lane id=":D0_11_0" index="0" speed="13.89" length="20.80" width="3.20" shape="404.80,89.60 404.80,110.40"/>
        <lane id=":D0_11_1" index="1" speed="13.89" length="20.80" width="3.20" shape="401.60,89.60 401.60,110.40"/>
    </edge>
    <edge id=":D0_13" function="internal">
        <lane id=":D0_13_0" index="0" speed="9.26" length="5.01" width="3.20" shape="401.60,89.60 400.89,94.56"/>
    </edge>
    <edge id=":D0_14" function="internal">
        <lane id=":D0_14_0" index="0" speed="3.65" length="1.44" width="3.20" shape="401.60,89.60 400.80,90.80"/>
    </edge>
    <edge id=":D0_24" function="internal">
        <lane id=":D0_24_0" index="0" speed="9.26" length="14.34" width="3.20" shape="400.89,94.56 400.85,94.85 398.60,98.60 394.85,100.85 389.60,101.60"/>
    </edge>
    <edge id=":D0_25" function="internal">
        <lane id=":D0_25_0" index="0" speed="3.65" length="3.23" width="3.20" shape="400.80,90.80 400.00,91.20 399.20,90.80 398.40,89.60"/>
    </edge>
    <edge id=":D0_15" function="internal">
        <lane id=":D0_15_0" index="0" speed="6.51" length="9.03" width="3.20" shape="389.60,95.20 392.05,94.85 393.80,93.80 394.85,92.05 395.20,89.60"/>
    </edge>
    <edge id=":D0_16" function="internal">
        <lane id=":D0_16_0" index="0" speed="13.89" length="20.80" width="3.20" shape="389.60,95.20 410.40,95.20"/>
        <lane id=":D0_16_1" index="1" speed="13.89" length="20.80" width="3.20" shape="389.60,98.40 410.40,98.40"/>
    </edge>
    <edge id=":D0_18" function="internal">
        <lane id=":D0_18_0" index="0" speed="9.26" length="5.01" width="3.20" shape="389.60,98.40 394.56,99.11"/>
    </edge>
    <edge id=":D0_19" function="internal">
        <lane id=":D0_19_0" index="0" speed="3.65" length="1.44" width="3.20" shape="389.60,98.40 390.80,99.20"/>
    </edge>
    <edge id=":D0_26" function="internal">
        <lane id=":D0_26_0" index="0" speed="9.26" length="14.34" width="3.20" shape="394.56,99.11 394.85,99.15 398.60,101.40 400.85,105.15 401.60,110.40"/>
    </edge>
    <edge id=":D0_27" function="internal">
        <lane id=":D0_27_0" index="0" speed="3.65" length="3.23" width="3.20" shape="390.80,99.20 391.20,100.00 390.80,100.80 389.60,101.60"/>
    </edge>
    <edge id=":D1_0" function="internal">
        <lane id=":D1_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="395.20,210.40 394.85,207.95 393.80,206.20 392.05,205.15 389.60,204.80"/>
    </edge>
    <edge id=":D1_1" function="internal">
        <lane id=":D1_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="395.20,210.40 395.20,189.60"/>
        <lane id=":D1_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="398.40,210.40 398.40,189.60"/>
    </edge>
    <edge id=":D1_3" function="internal">
        <lane id=":D1_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="398.40,210.40 399.11,205.44"/>
    </edge>
    <edge id=":D1_4" function="internal">
        <lane id=":D1_4_0" index="0" speed="3.65" length="1.44" width="3.20" shape="398.40,210.40 399.20,209.20"/>
    </edge>
    <edge id=":D1_20" function="internal">
        <lane id=":D1_20_0" index="0" speed="9.26" length="14.34" width="3.20" shape="399.11,205.44 399.15,205.15 401.40,201.40 405.15,199.15 410.40,198.40"/>
    </edge>
    <edge id=":D1_21" function="internal">
        <lane id=":D1_21_0" index="0" speed="3.65" length="3.23" width="3.20" shape="399.20,209.20 400.00,208.80 400.80,209.20 401.60,210.40"/>
    </edge>
    <edge id=":D1_5" function="internal">
        <lane id=":D1_5_0" index="0" speed="6.51" length="9.03" width="3.20" shape="410.40,204.80 407.95,205.15 406.20,206.20 405.15,207.95 404.80,210.40"/>
    </edge>
    <edge id=":D1_6" function="internal">
        <lane id=":D1_6_0" index="0" speed="13.89" length="20.80" width="3.20" shape="410.40,204.80 389.60,204.80"/>
        <lane id=":D1_6_1" index="1" speed="13.89" length="20.80" width="3.20" shape="410.40,201.60 389.60,201.60"/>
    </edge>
    <edge id=":D1_8" function="internal">
        <lane id=":D1_8_0" index="0" speed="9.26" length="5.01" width="3.20" shape="410.40,201.60 405.44,200.89"/>
    </edge>
    <edge id=":D1_9" function="internal">
        <lane id=":D1_9_0" index="0" speed="3.65" length="1.44" width="3.20" shape="410.40,201.60 409.20,200.80"/>
    </edge>
    <edge id=":D1_22" function="internal">
        <lane id=":D1_22_0" index="0" speed="9.26" length="14.34" width="3.20" shape="405.44,200.89 405.15,200.85 401.40,198.60 399.15,194.85 398.40,189.60"/>
    </edge>
    <edge id=":D1_23" function="internal">
        <lane id=":D1_23_0" index="0" speed="3.65" length="3.23" width="3.20" shape="409.20,200.80 408.80,200.00 409.20,199.20 410.40,198.40"/>
    </edge>
    <edge id=":D1_10" function="internal">
        <lane id=":D1_10_0" index="0" speed="6.51" length="9.03" width="3.20" shape="404.80,189.60 405.15,192.05 406.20,193.80 407.95,194.85 410.40,195.20"/>
    </edge>
    <edge id=":D1_11" function="internal">
        <lane id=":D1_11_0" index="0" speed="13.89" length="20.80" width="3.20" shape="404.80,189.60 404.80,210.40"/>
        <lane id=":D1_11_1" index="1" speed="13.89" length="20.80" width="3.20" shape="401.60,189.60 401.60,210.40"/>
    </edge>
    <edge id=":D1_13" function="internal">
        <lane id=":D1_13_0" index="0" speed="9.26" length="5.01" width="3.20" shape="401.60,189.60 400.89,194.56"/>
    </edge>
    <edge id=":D1_14" function="internal">
        <lane id=":D1_14_0" index="0" speed="3.65" length="1.44" width="3.20" shape="401.60,189.60 400.80,190.80"/>
    </edge>
    <edge id=":D1_24" function="internal">
        <lane id=":D1_24_0" index="0" speed="9.26" length="14.34" width="3.20" shape="400.89,194.56 400.85,194.85 398.60,198.60 394.85,200.85 389.60,201.60"/>
    </edge>
    <edge id=":D1_25" function="internal">
        <lane id=":D1_25_0" index="0" speed="3.65" length="3.23" width="3.20" shape="400.80,190.80 400.00,191.20 399.20,190.80 398.40,189.60"/>
    </edge>
    <edge id=":D1_15" function="internal">
        <lane id=":D1_15_0" index="0" speed="6.51" length="9.03" width="3.20" shape="389.60,195.20 392.05,194.85 393.80,193.80 394.85,192.05 395.20,189.60"/>
    </edge>
    <edge id=":D1_16" function="internal">
        <lane id=":D1_16_0" index="0" speed="13.89" length="20.80" width="3.20" shape="389.60,195.20 410.40,195.20"/>
        <lane id=":D1_16_1" index="1" speed="13.89" length="20.80" width="3.20" shape="389.60,198.40 410.40,198.40"/>
    </edge>
    <edge id=":D1_18" function="internal">
        <lane id=":D1_18_0" index="0" speed="9.26" length="5.01" width="3.20" shape="389.60,198.40 394.56,199.11"/>
    </edge>
    <edge id=":D1_19" function="internal">
        <lane id=":D1_19_0" index="0" speed="3.65" length="1.44" width="3.20" shape="389.60,198.40 390.80,199.20"/>
    </edge>
    <edge id=":D1_26" function="internal">
        <lane id=":D1_26_0" index="0" speed="9.26" length="14.34" width="3.20" shape="394.56,199.11 394.85,199.15 398.60,201.40 400.85,205.15 401.60,210.40"/>
    </edge>
    <edge id=":D1_27" function="internal">
        <lane id=":D1_27_0" index="0" speed="3.65" length="3.23" width="3.20" shape="390.80,199.20 391.20,200.00 390.80,200.80 389.60,201.60"/>
    </edge>
    <edge id=":D2_0" function="internal">
        <lane id=":D2_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="395.20,310.40 394.85,307.95 393.80,306.20 392.05,305.15 389.60,304.80"/>
    </edge>
    <edge id=":D2_1" function="internal">
        <lane id=":D2_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="395.20,310.40 395.20,289.60"/>
        <lane id=":D2_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="398.40,310.40 398.40,289.60"/>
    </edge>
    <edge id=":D2_3" function="internal">
        <lane id=":D2_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="398.40,310.40 399.11,305.44"/>
    </edge>
    <edge id=":D2_4" function="internal">
        <lane id=":D2_4_0" index="0" speed="3.65" length="1.44" width="3.20" shape="398.40,310.40 399.20,309.20"/>
    </edge>
    <edge id=":D2_20" function="internal">
        <lane id=":D2_20_0" index="0" speed="9.26" length="14.34" width="3.20" shape="399.11,305.44 399.15,305.15 401.40,301.40 405.15,299.15 410.40,298.40"/>
    </edge>
    <edge id=":D2_21" function="internal">
        <lane id=":D2_21_0" index="0" speed="3.65" length="3.23" width="3.20" shape="399.20,309.20 400.00,308.80 400.80,309.20 401.60,310.40"/>
    </edge>
    <edge id=":D2_5" function="internal">
        <lane id=":D2_5_0" index="0" speed="6.51" length="9.03" width="3.20" shape="410.40,304.80 407.95,305.15 406.20,306.20 405.15,307.95 404.80,310.40"/>
    </edge>
    <edge id=":D2_6" function="internal">
        <lane id=":D2_6_0" index="0" speed="13.89" length="20.80" width="3.20" shape="410.40,304.80 389.60,304.80"/>
        <lane id=":D2_6_1" index="1" speed="13.89" length="20.80" width="3.20" shape="410.40,301.60 389.60,301.60"/>
    </edge>
    <edge id=":D2_8" function="internal">
        <lane id=":D2_8_0" index="0" speed="9.26" length="5.01" width="3.20" shape="410.40,301.60 405.44,300.89"/>
    </edge>
    <edge id=":D2_9" function="internal">
        <lane id=":D2_9_0" index="0" speed="3.65" length="1.44" width="3.20" shape="410.40,301.60 409.20,300.80"/>
    </edge>
    <edge id=":D2_22" function="internal">
        <lane id=":D2_22_0" index="0" speed="9.26" length="14.34" width="3.20" shape="405.44,300.89 405.15,300.85 401.40,298.60 399.15,294.85 398.40,289.60"/>
    </edge>
    <edge id=":D2_23" function="internal">
        <lane id=":D2_23_0" index="0" speed="3.65" length="3.23" width="3.20" shape="409.20,300.80 408.80,300.00 409.20,299.20 410.40,298.40"/>
    </edge>
    <edge id=":D2_10" function="internal">
        <lane id=":D2_10_0" index="0" speed="6.51" length="9.03" width="3.20" shape="404.80,289.60 405.15,292.05 406.20,293.80 407.95,294.85 410.40,295.20"/>
    </edge>
    <edge id=":D2_11" function="internal">
        <lane id=":D2_11_0" index="0" speed="13.89" length="20.80" width="3.20" shape="404.80,289.60 404.80,310.40"/>
        <lane id=":D2_11_1" index="1" speed="13.89" length="20.80" width="3.20" shape="401.60,289.60 401.60,310.40"/>
    </edge>
    <edge id=":D2_13" function="internal">
        <lane id=":D2_13_0" index="0" speed="9.26" length="5.01" width="3.20" shape="401.60,289.60 400.89,294.56"/>
    </edge>
    <edge id=":D2_14" function="internal">
        <lane id=":D2_14_0" index="0" speed="3.65" length="1.44" width="3.20" shape="401.60,289.60 400.80,290.80"/>
    </edge>
    <edge id=":D2_24" function="internal">
        <lane id=":D2_24_0" index="0" speed="9.26" length="14.34" width="3.20" shape="400.89,294.56 400.85,294.85 398.60,298.60 394.85,300.85 389.60,301.60"/>
    </edge>
    <edge id=":D2_25" function="internal">
        <lane id=":D2_25_0" index="0" speed="3.65" length="3.23" width="3.20" shape="400.80,290.80 400.00,291.20 399.20,290.80 398.40,289.60"/>
    </edge>
    <edge id=":D2_15" function="internal">
        <lane id=":D2_15_0" index="0" speed="6.51" length="9.03" width="3.20" shape="389.60,295.20 392.05,294.85 393.80,293.80 394.85,292.05 395.20,289.60"/>
    </edge>
    <edge id=":D2_16" function="internal">
        <lane id=":D2_16_0" index="0" speed="13.89" length="20.80" width="3.20" shape="389.60,295.20 410.40,295.20"/>
        <lane id=":D2_16_1" index="1" speed="13.89" length="20.80" width="3.20" shape="389.60,298.40 410.40,298.40"/>
    </edge>
    <edge id=":D2_18" function="internal">
        <lane id=":D2_18_0" index="0" speed="9.26" length="5.01" width="3.20" shape="389.60,298.40 394.56,299.11"/>
    </edge>
    <edge id=":D2_19" function="internal">
        <lane id=":D2_19_0" index="0" speed="3.65" length="1.44" width="3.20" shape="389.60,298.40 390.80,299.20"/>
    </edge>
    <edge id=":D2_26" function="internal">
        <lane id=":D2_26_0" index="0" speed="9.26" length="14.34" width="3.20" shape="394.56,299.11 394.85,299.15 398.60,301.40 400.85,305.15 401.60,310.40"/>
    </edge>
    <edge id=":D2_27" function="internal">
        <lane id=":D2_27_0" index="0" speed="3.65" length="3.23" width="3.20" shape="390.80,299.20 391.20,300.00 390.80,300.80 389.60,301.60"/>
    </edge>
    <edge id=":D3_0" function="internal">
        <lane id=":D3_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="395.20,410.40 394.85,407.95 393.80,406.20 392.05,405.15 389.60,404.80"/>
    </edge>
    <edge id=":D3_1" function="internal">
        <lane id=":D3_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="395.20,410.40 395.20,389.60"/>
        <lane id=":D3_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="398.40,410.40 398.40,389.60"/>
    </edge>
    <edge id=":D3_3" function="internal">
        <lane id=":D3_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="398.40,410.40 399.11,405.44"/>
    </edge>
    <edge id=":D3_4" function="internal">
        <lane id=":D3_4_0" index="0" speed="3.65" length="1.44" width="3.20" shape="398.40,410.40 399.20,409.20"/>
    </edge>
    <edge id=":D3_20" function="internal">
        <lane id=":D3_20_0" index="0" speed="9.26" length="14.34" width="3.20" shape="399.11,405.44 399.15,405.15 401.40,401.40 405.15,399.15 410.40,398.40"/>
    </edge>
    <edge id=":D3_21" function="internal">
        <lane id=":D3_21_0" index="0" speed="3.65" length="3.23" width="3.20" shape="399.20,409.20 400.00,408.80 400.80,409.20 401.60,410.40"/>
    </edge>
    <edge id=":D3_5" function="internal">
        <lane id=":D3_5_0" index="0" speed="6.51" length="9.03" width="3.20" shape="410.40,404.80 407.95,405.15 406.20,406.20 405.15,407.95 404.80,410.40"/>
    </edge>
    <edge id=":D3_6" function="internal">
        <lane id=":D3_6_0" index="0" speed="13.89" length="20.80" width="3.20" shape="410.40,404.80 389.60,404.80"/>
        <lane id=":D3_6_1" index="1" speed="13.89" length="20.80" width="3.20" shape="410.40,401.60 389.60,401.60"/>
    </edge>
    <edge id=":D3_8" function="internal">
        <lane id=":D3_8_0" index="0" speed="9.26" length="5.01" width="3.20" shape="410.40,401.60 405.44,400.89"/>
    </edge>
    <edge id=":D3_9" function="internal">
        <lane id=":D3_9_0" index="0" speed="3.65" length="1.44" width="3.20" shape="410.40,401.60 409.20,400.80"/>
    </edge>
    <edge id=":D3_22" function="internal">
        <lane id=":D3_22_0" index="0" speed="9.26" length="14.34" width="3.20" shape="405.44,400.89 405.15,400.85 401.40,398.60 399.15,394.85 398.40,389.60"/>
    </edge>
    <edge id=":D3_23" function="internal">
        <lane id=":D3_23_0" index="0" speed="3.65" length="3.23" width="3.20" shape="409.20,400.80 408.80,400.00 409.20,399.20 410.40,398.40"/>
    </edge>
    <edge id=":D3_10" function="internal">
        <lane id=":D3_10_0" index="0" speed="6.51" length="9.03" width="3.20" shape="404.80,389.60 405.15,392.05 406.20,393.80 407.95,394.85 410.40,395.20"/>
    </edge>
    <edge id=":D3_11" function="internal">
        <lane id=":D3_11_0" index="0" speed="13.89" length="20.80" width="3.20" shape="404.80,389.60 404.80,410.40"/>
        <lane id=":D3_11_1" index="1" speed="13.89" length="20.80" width="3.20" shape="401.60,389.60 401.60,410.40"/>
    </edge>
    <edge id=":D3_13" function="internal">
        <lane id=":D3_13_0" index="0" speed="9.26" length="5.01" width="3.20" shape="401.60,389.60 400.89,394.56"/>
    </edge>
    <edge id=":D3_14" function="internal">
        <lane id=":D3_14_0" index="0" speed="3.65" length="1.44" width="3.20" shape="401.60,389.60 400.80,390.80"/>
    </edge>
    <edge id=":D3_24" function="internal">
        <lane id=":D3_24_0" index="0" speed="9.26" length="14.34" width="3.20" shape="400.89,394.56 400.85,394.85 398.60,398.60 394.85,400.85 389.60,401.60"/>
    </edge>
    <edge id=":D3_25" function="internal">
        <lane id=":D3_25_0" index="0" speed="3.65" length="3.23" width="3.20" shape="400.80,390.80 400.00,391.20 399.20,390.80 398.40,389.60"/>
    </edge>
    <edge id=":D3_15" function="internal">
        <lane id=":D3_15_0" index="0" speed="6.51" length="9.03" width="3.20" shape="389.60,395.20 392.05,394.85 393.80,393.80 394.85,392.05 395.20,389.60"/>
    </edge>
    <edge id=":D3_16" function="internal">
        <lane id=":D3_16_0" index="0" speed="13.89" length="20.80" width="3.20" shape="389.60,395.20 410.40,395.20"/>
        <lane id=":D3_16_1" index="1" speed="13.89" length="20.80" width="3.20" shape="389.60,398.40 410.40,398.40"/>
    </edge>
    <edge id=":D3_18" function="internal">
        <lane id=":D3_18_0" index="0" speed="9.26" length="5.01" width="3.20" shape="389.60,398.40 394.56,399.11"/>
    </edge>
    <edge id=":D3_19" function="internal">
        <lane id=":D3_19_0" index="0" speed="3.65" length="1.44" width="3.20" shape="389.60,398.40 390.80,399.20"/>
    </edge>
    <edge id=":D3_26" function="internal">
        <lane id=":D3_26_0" index="0" speed="9.26" length="14.34" width="3.20" shape="394.56,399.11 394.85,399.15 398.60,401.40 400.85,405.15 401.60,410.40"/>
    </edge>
    <edge id=":D3_27" function="internal">
        <lane id=":D3_27_0" index="0" speed="3.65" length="3.23" width="3.20" shape="390.80,399.20 391.20,400.00 390.80,400.80 389.60,401.60"/>
    </edge>
    <edge id=":D4_0" function="internal">
        <lane id=":D4_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="395.20,510.40 394.85,507.95 393.80,506.20 392.05,505.15 389.60,504.80"/>
    </edge>
    <edge id=":D4_1" function="internal">
        <lane id=":D4_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="395.20,510.40 395.20,489.60"/>
        <lane id=":D4_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="398.40,510.40 398.40,489.60"/>
    </edge>
    <edge id=":D4_3" function="internal">
        <lane id=":D4_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="398.40,510.40 399.11,505.44"/>
    </edge>
    <edge id=":D4_4" function="internal">
        <lane id=":D4_4_0" index="0" speed="3.65" length="1.44" width="3.20" shape="398.40,510.40 399.20,509.20"/>
    </edge>
    <edge id=":D4_20" function="internal">
        <lane id=":D4_20_0" index="0" speed="9.26" length="14.34" width="3.20" shape="399.11,505.44 399.15,505.15 401.40,501.40 405.15,499.15 410.40,498.40"/>
    </edge>
    <edge id=":D4_21" function="internal">
        <lane id=":D4_21_0" index="0" speed="3.65" length="3.23" width="3.20" shape="399.20,509.20 400.00,508.80 400.80,509.20 401.60,510.40"/>
    </edge>
    <edge id=":D4_5" function="internal">
        <lane id=":D4_5_0" index="0" speed="6.51" length="9.03" width="3.20" shape="410.40,504.80 407.95,505.15 406.20,506.20 405.15,507.95 404.80,510.40"/>
    </edge>
    <edge id=":D4_6" function="internal">
        <lane id=":D4_6_0" index="0" speed="13.89" length="20.80" width="3.20" shape="410.40,504.80 389.60,504.80"/>
        <lane id=":D4_6_1" index="1" speed="13.89" length="20.80" width="3.20" shape="410.40,501.60 389.60,501.60"/>
    </edge>
    <edge id=":D4_8" function="internal">
        <lane id=":D4_8_0" index="0" speed="9.26" length="5.01" width="3.20" shape="410.40,501.60 405.44,500.89"/>
    </edge>
    <edge id=":D4_9" function="internal">
        <lane id=":D4_9_0" index="0" speed="3.65" length="1.44" width="3.20" shape="410.40,501.60 409.20,500.80"/>
    </edge>
    <edge id=":D4_22" function="internal">
        <lane id=":D4_22_0" index="0" speed="9.26" length="14.34" width="3.20" shape="405.44,500.89 405.15,500.85 401.40,498.60 399.15,494.85 398.40,489.60"/>
    </edge>
    <edge id=":D4_23" function="internal">
        <lane id=":D4_23_0" index="0" speed="3.65" length="3.23" width="3.20" shape="409.20,500.80 408.80,500.00 409.20,499.20 410.40,498.40"/>
    </edge>
    <edge id=":D4_10" function="internal">
        <lane id=":D4_10_0" index="0" speed="6.51" length="9.03" width="3.20" shape="404.80,489.60 405.15,492.05 406.20,493.80 407.95,494.85 410.40,495.20"/>
    </edge>
    <edge id=":D4_11" function="internal">
        <lane id=":D4_11_0" index="0" speed="13.89" length="20.80" width="3.20" shape="404.80,489.60 404.80,510.40"/>
        <lane id=":D4_11_1" index="1" speed="13.89" length="20.80" width="3.20" shape="401.60,489.60 401.60,510.40"/>
    </edge>
    <edge id=":D4_13" function="internal">
        <lane id=":D4_13_0" index="0" speed="9.26" length="5.01" width="3.20" shape="401.60,489.60 400.89,494.56"/>
    </edge>
    <edge id=":D4_14" function="internal">
        <lane id=":D4_14_0" index="0" speed="3.65" length="1.44" width="3.20" shape="401.60,489.60 400.80,490.80"/>
    </edge>
    <edge id=":D4_24" function="internal">
        <lane id=":D4_24_0" index="0" speed="9.26" length="14.34" width="3.20" shape="400.89,494.56 400.85,494.85 398.60,498.60 394.85,500.85 389.60,501.60"/>
    </edge>
    <edge id=":D4_25" function="internal">
        <lane id=":D4_25_0" index="0" speed="3.65" length="3.23" width="3.20" shape="400.80,490.80 400.00,491.20 399.20,490.80 398.40,489.60"/>
    </edge>
    <edge id=":D4_15" function="internal">
        <lane id=":D4_15_0" index="0" speed="6.51" length="9.03" width="3.20" shape="389.60,495.20 392.05,494.85 393.80,493.80 394.85,492.05 395.20,489.60"/>
    </edge>
    <edge id=":D4_16" function="internal">
        <lane id=":D4_16_0" index="0" speed="13.89" length="20.80" width="3.20" shape="389.60,495.20 410.40,495.20"/>
        <lane id=":D4_16_1" index="1" speed="13.89" length="20.80" width="3.20" shape="389.60,498.40 410.40,498.40"/>
    </edge>
    <edge id=":D4_18" function="internal">
        <lane id=":D4_18_0" index="0" speed="9.26" length="5.01" width="3.20" shape="389.60,498.40 394.56,499.11"/>
    </edge>
    <edge id=":D4_19" function="internal">
        <lane id=":D4_19_0" index="0" speed="3.65" length="1.44" width="3.20" shape="389.60,498.40 390.80,499.20"/>
    </edge>
    <edge id=":D4_26" function="internal">
        <lane id=":D4_26_0" index="0" speed="9.26" length="14.34" width="3.20" shape="394.56,499.11 394.85,499.15 398.60,501.40 400.85,505.15 401.60,510.40"/>
    </edge>
    <edge id=":D4_27" function="internal">
        <lane id=":D4_27_0" index="0" speed="3.65" length="3.23" width="3.20" shape="390.80,499.20 391.20,500.00 390.80,500.80 389.60,501.60"/>
    </edge>
    <edge id=":E0_0" function="internal">
        <lane id=":E0_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="495.20,110.40 494.85,107.95 493.80,106.20 492.05,105.15 489.60,104.80"/>
    </edge>
    <edge id=":E0_1" function="internal">
        <lane id=":E0_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="495.20,110.40 495.20,89.60"/>
        <lane id=":E0_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="498.40,110.40 498.40,89.60"/>
    </edge>
    <edge id=":E0_3" function="internal">
        <lane id=":E0_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="498.40,110.40 499.11,105.44"/>
    </edge>
    <edge id=":E0_4" function="internal">
        <lane id=":E0_4_0" index="0" speed="3.65" length="1.44" width="3.20" shape="498.40,110.40 499.20,109.20"/>
    </edge>
    <edge id=":E0_20" function="internal">
        <lane id=":E0_20_0" index="0" speed="9.26" length="14.34" width="3.20" shape="499.11,105.44 499.15,105.15 501.40,101.40 505.15,99.15 510.40,98.40"/>
    </edge>
    <edge id=":E0_21" function="internal">
        <lane id=":E0_21_0" index="0" speed="3.65" length="3.23" width="3.20" shape="499.20,109.20 500.00,108.80 500.80,109.20 501.60,110.40"/>
    </edge>
    <edge id=":E0_5" function="internal">
        <lane id=":E0_5_0" index="0" speed="6.51" length="9.03" width="3.20" shape="510.40,104.80 507.95,105.15 506.20,106.20 505.15,107.95 504.80,110.40"/>
    </edge>
    <edge id=":E0_6" function="internal">
        <lane id=":E0_6_0" index="0" speed="13.89" length="20.80" width="3.20" shape="510.40,104.80 489.60,104.80"/>
        <lane id=":E0_6_1" index="1" speed="13.89" length="20.80" width="3.20" shape="510.40,101.60 489.60,101.60"/>
    </edge>
    <edge id=":E0_8" function="internal">
        <lane id=":E0_8_0" index="0" speed="9.26" length="5.01" width="3.20" shape="510.40,101.60 505.44,100.89"/>
    </edge>
    <edge id=":E0_9" function="internal">
        <lane id=":E0_9_0" index="0" speed="3.65" length="1.44" width="3.20" shape="510.40,101.60 509.20,100.80"/>
    </edge>
    <edge id=":E0_22" function="internal">
        <lane id=":E0_22_0" index="0" speed="9.26" length="14.34" width="3.20" shape="505.44,100.89 505.15,100.85 501.40,98.60 499.15,94.85 498.40,89.60"/>
    </edge>
    <edge id=":E0_23" function="internal">
        <lane id=":E0_23_0" index="0" speed="3.65" length="3.23" width="3.20" shape="509.20,100.80 508.80,100.00 509.20,99.20 510.40,98.40"/>
    </edge>
    <edge id=":E0_10" function="internal">
        <lane id=":E0_10_0" index="0" speed="6.51" length="9.03" width="3.20" shape="504.80,89.60 505.15,92.05 506.20,93.80 507.95,94.85 510.40,95.20"/>
    </edge>
    <edge id=":E0_11" function="internal">
        <lane id=":E0_11_0" index="0" speed="13.89" length="20.80" width="3.20" shape="504.80,89.60 504.80,110.40"/>
        <lane id=":E0_11_1" index="1" speed="13.89" length="20.80" width="3.20" shape="501.60,89.60 501.60,110.40"/>
    </edge>
    <edge id=":E0_13" function="internal">
        <lane id=":E0_13_0" index="0" speed="9.26" length="5.01" width="3.20" shape="501.60,89.60 500.89,94.56"/>
    </edge>
    <edge id=":E0_14" function="internal">
        <lane id=":E0_14_0" index="0" speed="3.65" length="1.44" width="3.20" shape="501.60,89.60 500.80,90.80"/>
    </edge>
    <edge id=":E0_24" function="internal">
        <lane id=":E0_24_0" index="0" speed="9.26" length="14.34" width="3.20" shape="500.89,94.56 500.85,94.85 498.60,98.60 494.85,100.85 489.60,101.60"/>
    </edge>
    <edge id=":E0_25" function="internal">
        <lane id=":E0_25_0" index="0" speed="3.65" length="3.23" width="3.20" shape="500.80,90.80 500.00,91.20 499.20,90.80 498.40,89.60"/>
    </edge>
    <edge id=":E0_15" function="internal">
        <lane id=":E0_15_0" index="0" speed="6.51" length="9.03" width="3.20" shape="489.60,95.20 492.05,94.85 493.80,93.80 494.85,92.05 495.20,89.60"/>
    </edge>
    <edge id=":E0_16" function="internal">
        <lane id=":E0_16_0" index="0" speed="13.89" length="20.80" width="3.20" shape="489.60,95.20 510.40,95.20"/>
        <lane id=":E0_16_1" index="1" speed="13.89" length="20.80" width="3.20" shape="489.60,98.40 510.40,98.40"/>
    </edge>
    <edge id=":E0_18" function="internal">
        <lane id=":E0_18_0" index="0" speed="9.26" length="5.01" width="3.20" shape="489.60,98.40 494.56,99.11"/>
    </edge>
    <edge id=":E0_19" function="internal">
        <lane id=":E0_19_0" index="0" speed="3.65" length="1.44" width="3.20" shape="489.60,98.40 490.80,99.20"/>
    </edge>
    <edge id=":E0_26" function="internal">
        <lane id=":E0_26_0" index="0" speed="9.26" length="14.34" width="3.20" shape="494.56,99.11 494.85,99.15 498.60,101.40 500.85,105.15 501.60,110.40"/>
    </edge>
    <edge id=":E0_27" function="internal">
        <lane id=":E0_27_0" index="0" speed="3.65" length="3.23" width="3.20" shape="490.80,99.20 491.20,100.00 490.80,100.80 489.60,101.60"/>
    </edge>
    <edge id=":E1_0" function="internal">
        <lane id=":E1_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="495.20,210.40 494.85,207.95 493.80,206.20 492.05,205.15 489.60,204.80"/>
    </edge>
    <edge id=":E1_1" function="internal">
        <lane id=":E1_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="495.20,210.40 495.20,189.60"/>
        <lane id=":E1_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="498.40,210.40 498.40,189.60"/>
    </edge>
    <edge id=":E1_3" function="internal">
        <lane id=":E1_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="498.40,210.40 499.11,205.44"/>
    </edge>
    <edge id=":E1_4" function="internal">
        <lane id=":E1_4_0" index="0" speed="3.65" length="1.44" width="3.20" shape="498.40,210.40 499.20,209.20"/>
    </edge>
    <edge id=":E1_20" function="internal">
        <lane id=":E1_20_0" index="0" speed="9.26" length="14.34" width="3.20" shape="499.11,205.44 499.15,205.15 501.40,201.40 505.15,199.15 510.40,198.40"/>
    </edge>
    <edge id=":E1_21" function="internal">
        <lane id=":E1_21_0" index="0" speed="3.65" length="3.23" width="3.20" shape="499.20,209.20 500.00,208.80 500.80,209.20 501.60,210.40"/>
    </edge>
    <edge id=":E1_5" function="internal">
        <lane id=":E1_5_0" index="0" speed="6.51" length="9.03" width="3.20" shape="510.40,204.80 507.95,205.15 506.20,206.20 505.15,207.95 504.80,210.40"/>
    </edge>
    <edge id=":E1_6" function="internal">
        <lane id=":E1_6_0" index="0" speed="13.89" length="20.80" width="3.20" shape="510.40,204.80 489.60,204.80"/>
        <lane id=":E1_6_1" index="1" speed="13.89" length="20.80" width="3.20" shape="510.40,201.60 489.60,201.60"/>
    </edge>
    <edge id=":E1_8" function="internal">
        <lane id=":E1_8_0" index="0" speed="9.26" length="5.01" width="3.20" shape="510.40,201.60 505.44,200.89"/>
    </edge>
    <edge id=":E1_9" function="internal">
        <lane id=":E1_9_0" index="0" speed="3.65" length="1.44" width="3.20" shape="510.40,201.60 509.20,200.80"/>
    </edge>
    <edge id=":E1_22" function="internal">
        <lane id=":E1_22_0" index="0" speed="9.26" length="14.34" width="3.20" shape="505.44,200.89 505.15,200.85 501.40,198.60 499.15,194.85 498.40,189.60"/>
    </edge>
    <edge id=":E1_23" function="internal">
        <lane id=":E1_23_0" index="0" speed="3.65" length="3.23" width="3.20" shape="509.20,200.80 508.80,200.00 509.20,199.20 510.40,198.40"/>
    </edge>
    <edge id=":E1_10" function="internal">
        <lane id=":E1_10_0" index="0" speed="6.51" length="9.03" width="3.20" shape="504.80,189.60 505.15,192.05 506.20,193.80 507.95,194.85 510.40,195.20"/>
    </edge>
    <edge id=":E1_11" function="internal">
        <lane id=":E1_11_0" index="0" speed="13.89" length="20.80" width="3.20" shape="504.80,189.60 504.80,210.40"/>
        <lane id=":E1_11_1" index="1" speed="13.89" length="20.80" width="3.20" shape="501.60,189.60 501.60,210.40"/>
    </edge>
    <edge id=":E1_13" function="internal">
        <lane id=":E1_13_0" index="0" speed="9.26" length="5.01" width="3.20" shape="501.60,189.60 500.89,194.56"/>
    </edge>
    <edge id=":E1_14" function="internal">
        <lane id=":E1_14_0" index="0" speed="3.65" length="1.44" width="3.20" shape="501.60,189.60 500.80,190.80"/>
    </edge>
    <edge id=":E1_24" function="internal">
        <lane id=":E1_24_0" index="0" speed="9.26" length="14.34" width="3.20" shape="500.89,194.56 500.85,194.85 498.60,198.60 494.85,200.85 489.60,201.60"/>
    </edge>
    <edge id=":E1_25" function="internal">
        <lane id=":E1_25_0" index="0" speed="3.65" length="3.23" width="3.20" shape="500.80,190.80 500.00,191.20 499.20,190.80 498.40,189.60"/>
    </edge>
    <edge id=":E1_15" function="internal">
        <lane id=":E1_15_0" index="0" speed="6.51" length="9.03" width="3.20" shape="489.60,195.20 492.05,194.85 493.80,193.80 494.85,192.05 495.20,189.60"/>
    </edge>
    <edge id=":E1_16" function="internal">
        <lane id=":E1_16_0" index="0" speed="13.89" length="20.80" width="3.20" shape="489.60,195.20 510.40,195.20"/>
        <lane id=":E1_16_1" index="1" speed="13.89" length="20.80" width="3.20" shape="489.60,198.40 510.40,198.40"/>
    </edge>
    <edge id=":E1_18" function="internal">
        <lane id=":E1_18_0" index="0" speed="9.26" length="5.01" width="3.20" shape="489.60,198.40 494.56,199.11"/>
    </edge>
    <edge id=":E1_19" function="internal">
        <lane id=":E1_19_0" index="0" speed="3.65" length="1.44" width="3.20" shape="489.60,198.40 490.80,199.20"/>
    </edge>
    <edge id=":E1_26" function="internal">
        <lane id=":E1_26_0" index="0" speed="9.26" length="14.34" width="3.20" shape="494.56,199.11 494.85,199.15 498.60,201.40 500.85,205.15 501.60,210.40"/>
    </edge>
    <edge id=":E1_27" function="internal">
        <lane id=":E1_27_0" index="0" speed="3.65" length="3.23" width="3.20" shape="490.80,199.20 491.20,200.00 490.80,200.80 489.60,201.60"/>
    </edge>
    <edge id=":E2_0" function="internal">
        <lane id=":E2_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="495.20,310.40 494.85,307.95 493.80,306.20 492.05,305.15 489.60,304.80"/>
    </edge>
    <edge id=":E2_1" function="internal">
        <lane id=":E2_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="495.20,310.40 495.20,289.60"/>
        <lane id=":E2_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="498.40,310.40 498.40,289.60"/>
    </edge>
    <edge id=":E2_3" function="internal">
        <lane id=":E2_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="498.40,310.40 499.11,305.44"/>
    </edge>
    <edge id=":E2_4" function="internal">
        <lane id=":E2_4_0" index="0" speed="3.65" length="1.44" width="3.20" shape="498.40,310.40 499.20,309.20"/>
    </edge>
    <edge id=":E2_20" function="internal">
        <lane id=":E2_20_0" index="0" speed="9.26" length="14.34" width="3.20" shape="499.11,305.44 499.15,305.15 501.40,301.40 505.15,299.15 510.40,298.40"/>
    </edge>
    <edge id=":E2_21" function="internal">
        <lane id=":E2_21_0" index="0" speed="3.65" length="3.23" width="3.20" shape="499.20,309.20 500.00,308.80 500.80,309.20 501.60,310.40"/>
    </edge>
    <edge id=":E2_5" function="internal">
        <lane id=":E2_5_0" index="0" speed="6.51" length="9.03" width="3.20" shape="510.40,304.80 507.95,305.15 506.20,306.20 505.15,307.95 504.80,310.40"/>
    </edge>
    <edge id=":E2_6" function="internal">
        <lane id=":E2_6_0" index="0" speed="13.89" length="20.80" width="3.20" shape="510.40,304.80 489.60,304.80"/>
        <lane id=":E2_6_1" index="1" speed="13.89" length="20.80" width="3.20" shape="510.40,301.60 489.60,301.60"/>
    </edge>
    <edge id=":E2_8" function="internal">
        <lane id=":E2_8_0" index="0" speed="9.26" length="5.01" width="3.20" shape="510.40,301.60 505.44,300.89"/>
    </edge>
    <edge id=":E2_9" function="internal">
        <lane id=":E2_9_0" index="0" speed="3.65" length="1.44" width="3.20" shape="510.40,301.60 509.20,300.80"/>
    </edge>
    <edge id=":E2_22" function="internal">
        <lane id=":E2_22_0" index="0" speed="9.26" length="14.34" width="3.20" shape="505.44,300.89 505.15,300.85 501.40,298.60 499.15,294.85 498.40,289.60"/>
    </edge>
    <edge id=":E2_23" function="internal">
        <lane id=":E2_23_0" index="0" speed="3.65" length="3.23" width="3.20" shape="509.20,300.80 508.80,300.00 509.20,299.20 510.40,298.40"/>
    </edge>
    <edge id=":E2_10" function="internal">
        <lane id=":E2_10_0" index="0" speed="6.51" length="9.03" width="3.20" shape="504.80,289.60 505.15,292.05 506.20,293.80 507.95,294.85 510.40,295.20"/>
    </edge>
    <edge id=":E2_11" function="internal">
        <lane id=":E2_11_0" index="0" speed="13.89" length="20.80" width="3.20" shape="504.80,289.60 504.80,310.40"/>
        <lane id=":E2_11_1" index="1" speed="13.89" length="20.80" width="3.20" shape="501.60,289.60 501.60,310.40"/>
    </edge>
    <edge id=":E2_13" function="internal">
        <lane id=":E2_13_0" index="0" speed="9.26" length="5.01" width="3.20" shape="501.60,289.60 500.89,294.56"/>
    </edge>
    <edge id=":E2_14" function="internal">
        <lane id=":E2_14_0" index="0" speed="3.65" length="1.44" width="3.20" shape="501.60,289.60 500.80,290.80"/>
    </edge>
    <edge id=":E2_24" function="internal">
        <lane id=":E2_24_0" index="0" speed="9.26" length="14.34" width="3.20" shape="500.89,294.56 500.85,294.85 498.60,298.60 494.85,300.85 489.60,301.60"/>
    </edge>
    <edge id=":E2_25" function="internal">
        <lane id=":E2_25_0" index="0" speed="3.65" length="3.23" width="3.20" shape="500.80,290.80 500.00,291.20 499.20,290.80 498.40,289.60"/>
    </edge>
    <edge id=":E2_15" function="internal">
        <lane id=":E2_15_0" index="0" speed="6.51" length="9.03" width="3.20" shape="489.60,295.20 492.05,294.85 493.80,293.80 494.85,292.05 495.20,289.60"/>
    </edge>
    <edge id=":E2_16" function="internal">
        <lane id=":E2_16_0" index="0" speed="13.89" length="20.80" width="3.20" shape="489.60,295.20 510.40,295.20"/>
        <lane id=":E2_16_1" index="1" speed="13.89" length="20.80" width="3.20" shape="489.60,298.40 510.40,298.40"/>
    </edge>
    <edge id=":E2_18" function="internal">
        <lane id=":E2_18_0" index="0" speed="9.26" length="5.01" width="3.20" shape="489.60,298.40 494.56,299.11"/>
    </edge>
    <edge id=":E2_19" function="internal">
        <lane id=":E2_19_0" index="0" speed="3.65" length="1.44" width="3.20" shape="489.60,298.40 490.80,299.20"/>
    </edge>
    <edge id=":E2_26" function="internal">
        <lane id=":E2_26_0" index="0" speed="9.26" length="14.34" width="3.20" shape="494.56,299.11 494.85,299.15 498.60,301.40 500.85,305.15 501.60,310.40"/>
    </edge>
    <edge id=":E2_27" function="internal">
        <lane id=":E2_27_0" index="0" speed="3.65" length="3.23" width="3.20" shape="490.80,299.20 491.20,300.00 490.80,300.80 489.60,301.60"/>
    </edge>
    <edge id=":E3_0" function="internal">
        <lane id=":E3_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="495.20,410.40 494.85,407.95 493.80,406.20 492.05,405.15 489.60,404.80"/>
    </edge>
    <edge id=":E3_1" function="internal">
        <lane id=":E3_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="495.20,410.40 495.20,389.60"/>
        <lane id=":E3_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="498.40,410.40 498.40,389.60"/>
    </edge>
    <edge id=":E3_3" function="internal">
        <lane id=":E3_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="498.40,410.40 499.11,405.44"/>
    </edge>
    <edge id=":E3_4" function="internal">
        <lane id=":E3_4_0" index="0" speed="3.65" length="1.44" width="3.20" shape="498.40,410.40 499.20,409.20"/>
    </edge>
    <edge id=":E3_20" function="internal">
        <lane id=":E3_20_0" index="0" speed="9.26" length="14.34" width="3.20" shape="499.11,405.44 499.15,405.15 501.40,401.40 505.15,399.15 510.40,398.40"/>
    </edge>
    <edge id=":E3_21" function="internal">
        <lane id=":E3_21_0" index="0" speed="3.65" length="3.23" width="3.20" shape="499.20,409.20 500.00,408.80 500.80,409.20 501.60,410.40"/>
    </edge>
    <edge id=":E3_5" function="internal">
        <lane id=":E3_5_0" index="0" speed="6.51" length="9.03" width="3.20" shape="510.40,404.80 507.95,405.15 506.20,406.20 505.15,407.95 504.80,410.40"/>
    </edge>
    <edge id=":E3_6" function="internal">
        <lane id=":E3_6_0" index="0" speed="13.89" length="20.80" width="3.20" shape="510.40,404.80 489.60,404.80"/>
        <lane id=":E3_6_1" index="1" speed="13.89" length="20.80" width="3.20" shape="510.40,401.60 489.60,401.60"/>
    </edge>
    <edge id=":E3_8" function="internal">
        <lane id=":E3_8_0" index="0" speed="9.26" length="5.01" width="3.20" shape="510.40,401.60 505.44,400.89"/>
    </edge>
    <edge id=":E3_9" function="internal">
        <lane id=":E3_9_0" index="0" speed="3.65" length="1.44" width="3.20" shape="510.40,401.60 509.20,400.80"/>
    </edge>
    <edge id=":E3_22" function="internal">
        <lane id=":E3_22_0" index="0" speed="9.26" length="14.34" width="3.20" shape="505.44,400.89 505.15,400.85 501.40,398.60 499.15,394.85 498.40,389.60"/>
    </edge>
    <edge id=":E3_23" function="internal">
        <lane id=":E3_23_0" index="0" speed="3.65" length="3.23" width="3.20" shape="509.20,400.80 508.80,400.00 509.20,399.20 510.40,398.40"/>
    </edge>
    <edge id=":E3_10" function="internal">
        <lane id=":E3_10_0" index="0" speed="6.51" length="9.03" width="3.20" shape="504.80,389.60 505.15,392.05 506.20,393.80 507.95,394.85 510.40,395.20"/>
    </edge>
    <edge id=":E3_11" function="internal">
        <lane id=":E3_11_0" index="0" speed="13.89" length="20.80" width="3.20" shape="504.80,389.60 504.80,410.40"/>
        <lane id=":E3_11_1" index="1" speed="13.89" length="20.80" width="3.20" shape="501.60,389.60 501.60,410.40"/>
    </edge>
    <edge id=":E3_13" function="internal">
        <lane id=":E3_13_0" index="0" speed="9.26" length="5.01" width="3.20" shape="501.60,389.60 500.89,394.56"/>
    </edge>
    <edge id=":E3_14" function="internal">
        <lane id=":E3_14_0" index="0" speed="3.65" length="1.44" width="3.20" shape="501.60,389.60 500.80,390.80"/>
    </edge>
    <edge id=":E3_24" function="internal">
        <lane id=":E3_24_0" index="0" speed="9.26" length="14.34" width="3.20" shape="500.89,394.56 500.85,394.85 498.60,398.60 494.85,400.85 489.60,401.60"/>
    </edge>
    <edge id=":E3_25" function="internal">
        <lane id=":E3_25_0" index="0" speed="3.65" length="3.23" width="3.20" shape="500.80,390.80 500.00,391.20 499.20,390.80 498.40,389.60"/>
    </edge>
    <edge id=":E3_15" function="internal">
        <lane id=":E3_15_0" index="0" speed="6.51" length="9.03" width="3.20" shape="489.60,395.20 492.05,394.85 493.80,393.80 494.85,392.05 495.20,389.60"/>
    </edge>
    <edge id=":E3_16" function="internal">
        <lane id=":E3_16_0" index="0" speed="13.89" length="20.80" width="3.20" shape="489.60,395.20 510.40,395.20"/>
        <lane id=":E3_16_1" index="1" speed="13.89" length="20.80" width="3.20" shape="489.60,398.40 510.40,398.40"/>
    </edge>
    <edge id=":E3_18" function="internal">
        <lane id=":E3_18_0" index="0" speed="9.26" length="5.01" width="3.20" shape="489.60,398.40 494.56,399.11"/>
    </edge>
    <edge id=":E3_19" function="internal">
        <lane id=":E3_19_0" index="0" speed="3.65" length="1.44" width="3.20" shape="489.60,398.40 490.80,399.20"/>
    </edge>
    <edge id=":E3_26" function="internal">
        <lane id=":E3_26_0" index="0" speed="9.26" length="14.34" width="3.20" shape="494.56,399.11 494.85,399.15 498.60,401.40 500.85,405.15 501.60,410.40"/>
    </edge>
    <edge id=":E3_27" function="internal">
        <lane id=":E3_27_0" index="0" speed="3.65" length="3.23" width="3.20" shape="490.80,399.20 491.20,400.00 490.80,400.80 489.60,401.60"/>
    </edge>
    <edge id=":E4_0" function="internal">
        <lane id=":E4_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="495.20,510.40 494.85,507.95 493.80,506.20 492.05,505.15 489.60,504.80"/>
    </edge>
    <edge id=":E4_1" function="internal">
        <lane id=":E4_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="495.20,510.40 495.20,489.60"/>
        <lane id=":E4_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="498.40,510.40 498.40,489.60"/>
    </edge>
    <edge id=":E4_3" function="internal">
        <lane id=":E4_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="498.40,510.40 499.11,505.44"/>
    </edge>
    <edge id=":E4_4" function="internal">
        <lane id=":E4_4_0" index="0" speed="3.65" length="1.44" width="3.20" shape="498.40,510.40 499.20,509.20"/>
    </edge>
    <edge id=":E4_20" function="internal">
        <lane id=":E4_20_0" index="0" speed="9.26" length="14.34" width="3.20" shape="499.11,505.44 499.15,505.15 501.40,501.40 505.15,499.15 510.40,498.40"/>
    </edge>
    <edge id=":E4_21" function="internal">
        <lane id=":E4_21_0" index="0" speed="3.65" length="3.23" width="3.20" shape="499.20,509.20 500.00,508.80 500.80,509.20 501.60,510.40"/>
    </edge>
    <edge id=":E4_5" function="internal">
        <lane id=":E4_5_0" index="0" speed="6.51" length="9.03" width="3.20" shape="510.40,504.80 507.95,505.15 506.20,506.20 505.15,507.95 504.80,510.40"/>
    </edge>
    <edge id=":E4_6" function="internal">
        <lane id=":E4_6_0" index="0" speed="13.89" length="20.80" width="3.20" shape="510.40,504.80 489.60,504.80"/>
        <lane id=":E4_6_1" index="1" speed="13.89" length="20.80" width="3.20" shape="510.40,501.60 489.60,501.60"/>
    </edge>
    <edge id=":E4_8" function="internal">
        <lane id=":E4_8_0" index="0" speed="9.26" length="5.01" width="3.20" shape="510.40,501.60 505.44,500.89"/>
    </edge>
    <edge id=":E4_9" function="internal">
        <lane id=":E4_9_0" index="0" speed="3.65" length="1.44" width="3.20" shape="510.40,501.60 509.20,500.80"/>
    </edge>
    <edge id=":E4_22" function="internal">
        <lane id=":E4_22_0" index="0" speed="9.26" length="14.34" width="3.20" shape="505.44,500.89 505.15,500.85 501.40,498.60 499.15,494.85 498.40,489.60"/>
    </edge>
    <edge id=":E4_23" function="internal">
        <lane id=":E4_23_0" index="0" speed="3.65" length="3.23" width="3.20" shape="509.20,500.80 508.80,500.00 509.20,499.20 510.40,498.40"/>
    </edge>
    <edge id=":E4_10" function="internal">
        <lane id=":E4_10_0" index="0" speed="6.51" length="9.03" width="3.20" shape="504.80,489.60 505.15,492.05 506.20,493.80 507.95,494.85 510.40,495.20"/>
    </edge>
    <edge id=":E4_11" function="internal">
        <lane id=":E4_11_0" index="0" speed="13.89" length="20.80" width="3.20" shape="504.80,489.60 504.80,510.40"/>
        <lane id=":E4_11_1" index="1" speed="13.89" length="20.80" width="3.20" shape="501.60,489.60 501.60,510.40"/>
    </edge>
    <edge id=":E4_13" function="internal">
        <lane id=":E4_13_0" index="0" speed="9.26" length="5.01" width="3.20" shape="501.60,489.60 500.89,494.56"/>
    </edge>
    <edge id=":E4_14" function="internal">
        <lane id=":E4_14_0" index="0" speed="3.65" length="1.44" width="3.20" shape="501.60,489.60 500.80,490.80"/>
    </edge>
    <edge id=":E4_24" function="internal">
        <lane id=":E4_24_0" index="0" speed="9.26" length="14.34" width="3.20" shape="500.89,494.56 500.85,494.85 498.60,498.60 494.85,500.85 489.60,501.60"/>
    </edge>
    <edge id=":E4_25" function="internal">
        <lane id=":E4_25_0" index="0" speed="3.65" length="3.23" width="3.20" shape="500.80,490.80 500.00,491.20 499.20,490.80 498.40,489.60"/>
    </edge>
    <edge id=":E4_15" function="internal">
        <lane id=":E4_15_0" index="0" speed="6.51" length="9.03" width="3.20" shape="489.60,495.20 492.05,494.85 493.80,493.80 494.85,492.05 495.20,489.60"/>
    </edge>
    <edge id=":E4_16" function="internal">
        <lane id=":E4_16_0" index="0" speed="13.89" length="20.80" width="3.20" shape="489.60,495.20 510.40,495.20"/>
        <lane id=":E4_16_1" index="1" speed="13.89" length="20.80" width="3.20" shape="489.60,498.40 510.40,498.40"/>
    </edge>
    <edge id=":E4_18" function="internal">
        <lane id=":E4_18_0" index="0" speed="9.26" length="5.01" width="3.20" shape="489.60,498.40 494.56,499.11"/>
    </edge>
    <edge id=":E4_19" function="internal">
        <lane id=":E4_19_0" index="0" speed="3.65" length="1.44" width="3.20" shape="489.60,498.40 490.80,499.20"/>
    </edge>
    <edge id=":E4_26" function="internal">
        <lane id=":E4_26_0" index="0" speed="9.26" length="14.34" width="3.20" shape="494.56,499.11 494.85,499.15 498.60,501.40 500.85,505.15 501.60,510.40"/>
    </edge>
    <edge id=":E4_27" function="internal">
        <lane id=":E4_27_0" index="0" speed="3.65" length="3.23" width="3.20" shape="490.80,499.20 491.20,500.00 490.80,500.80 489.60,501.60"/>
    </edge>
    <edge id=":bottom0_0" function="internal">
        <lane id=":bottom0_0_0" index="0" speed="3.65" length="4.67" width="3.20" shape="98.40,0.00 99.20,-1.20 100.00,-1.60 100.80,-1.20 101.60,0.00"/>
    </edge>
    <edge id=":bottom1_0" function="internal">
        <lane id=":bottom1_0_0" index="0" speed="3.65" length="4.67" width="3.20" shape="198.40,0.00 199.20,-1.20 200.00,-1.60 200.80,-1.20 201.60,0.00"/>
    </edge>
    <edge id=":bottom2_0" function="internal">
        <lane id=":bottom2_0_0" index="0" speed="3.65" length="4.67" width="3.20" shape="298.40,0.00 299.20,-1.20 300.00,-1.60 300.80,-1.20 301.60,0.00"/>
    </edge>
    <edge id=":bottom3_0" function="internal">
        <lane id=":bottom3_0_0" index="0" speed="3.65" length="4.67" width="3.20" shape="398.40,0.00 399.20,-1.20 400.00,-1.60 400.80,-1.20 401.60,0.00"/>
    </edge>
    <edge id=":bottom4_0" function="internal">
        <lane id=":bottom4_0_0" index="0" speed="3.65" length="4.67" width="3.20" shape="498.40,0.00 499.20,-1.20 500.00,-1.60 500.80,-1.20 501.60,0.00"/>
    </edge>
    <edge id=":left0_0" function="internal">
        <lane id=":left0_0_0" index="0" speed="3.65" length="4.67" width="3.20" shape="0.00,101.60 -1.20,100.80 -1.60,100.00 -1.20,99.20 0.00,98.40"/>
    </edge>
    <edge id=":left1_0" function="internal">
        <lane id=":left1_0_0" index="0" speed="3.65" length="4.67" width="3.20" shape="0.00,201.60 -1.20,200.80 -1.60,200.00 -1.20,199.20 0.00,198.40"/>
    </edge>
    <edge id=":left2_0" function="internal">
        <lane id=":left2_0_0" index="0" speed="3.65" length="4.67" width="3.20" shape="0.00,301.60 -1.20,300.80 -1.60,300.00 -1.20,299.20 0.00,298.40"/>
    </edge>
    <edge id=":left3_0" function="internal">
        <lane id=":left3_0_0" index="0" speed="3.65" length="4.67" width="3.20" shape="0.00,401.60 -1.20,400.80 -1.60,400.00 -1.20,399.20 0.00,398.40"/>
    </edge>
    <edge id=":left4_0" function="internal">
        <lane id=":left4_0_0" index="0" speed="3.65" length="4.67" width="3.20" shape="0.00,501.60 -1.20,500.80 -1.60,500.00 -1.20,499.20 0.00,498.40"/>
    </edge>
    <edge id=":right0_0" function="internal">
        <lane id=":right0_0_0" index="0" speed="3.65" length="4.67" width="3.20" shape="600.00,98.40 601.20,99.20 601.60,100.00 601.20,100.80 600.00,101.60"/>
    </edge>
    <edge id=":right1_0" function="internal">
        <lane id=":right1_0_0" index="0" speed="3.65" length="4.67" width="3.20" shape="600.00,198.40 601.20,199.20 601.60,200.00 601.20,200.80 600.00,201.60"/>
    </edge>
    <edge id=":right2_0" function="internal">
        <lane id=":right2_0_0" index="0" speed="3.65" length="4.67" width="3.20" shape="600.00,298.40 601.20,299.20 601.60,300.00 601.20,300.80 600.00,301.60"/>
    </edge>
    <edge id=":right3_0" function="internal">
        <lane id=":right3_0_0" index="0" speed="3.65" length="4.67" width="3.20" shape="600.00,398.40 601.20,399.20 601.60,400.00 601.20,400.80 600.00,401.60"/>
    </edge>
    <edge id=":right4_0" function="internal">
        <lane id=":right4_0_0" index="0" speed="3.65" length="4.67" width="3.20" shape="600.00,498.40 601.20,499.20 601.60,500.00 601.20,500.80 600.00,501.60"/>
    </edge>
    <edge id=":top0_0" function="internal">
        <lane id=":top0_0_0" index="0" speed="3.65" length="4.67" width="3.20" shape="101.60,600.00 100.80,601.20 100.00,601.60 99.20,601.20 98.40,600.00"/>
    </edge>
    <edge id=":top1_0" function="internal">
        <lane id=":top1_0_0" index="0" speed="3.65" length="4.67" width="3.20" shape="201.60,600.00 200.80,601.20 200.00,601.60 199.20,601.20 198.40,600.00"/>
    </edge>
    <edge id=":top2_0" function="internal">
        <lane id=":top2_0_0" index="0" speed="3.65" length="4.67" width="3.20" shape="301.60,600.00 300.80,601.20 300.00,601.60 299.20,601.20 298.40,600.00"/>
    </edge>
    <edge id=":top3_0" function="internal">
        <lane id=":top3_0_0" index="0" speed="3.65" length="4.67" width="3.20" shape="401.60,600.00 400.80,601.20 400.00,601.60 399.20,601.20 398.40,600.00"/>
    </edge>
    <edge id=":top4_0" function="internal">
        <lane id=":top4_0_0" index="0" speed="3.65" length="4.67" width="3.20" shape="501.60,600.00 500.80,601.20 500.00,601.60 499.20,601.20 498.40,600.00"/>
    </edge>

    <edge id="A0A1" from="A0" to="A1" priority="-1">
        <lane id="A0A1_0" index="0" speed="13.89" length="79.20" width="3.20" shape="104.80,110.40 104.80,189.60"/>
        <lane id="A0A1_1" index="1" speed="13.89" length="79.20" width="3.20" shape="101.60,110.40 101.60,189.60"/>
    </edge>
    <edge id="A0B0" from="A0" to="B0" priority="-1">
        <lane id="A0B0_0" index="0" speed="13.89" length="79.20" width="3.20" shape="110.40,95.20 189.60,95.20"/>
        <lane id="A0B0_1" index="1" speed="13.89" length="79.20" width="3.20" shape="110.40,98.40 189.60,98.40"/>
    </edge>
    <edge id="A0bottom0" from="A0" to="bottom0" priority="-1">
        <lane id="A0bottom0_0" index="0" speed="13.89" length="89.60" width="3.20" shape="95.20,89.60 95.20,0.00"/>
        <lane id="A0bottom0_1" index="1" speed="13.89" length="89.60" width="3.20" shape="98.40,89.60 98.40,0.00"/>
    </edge>
    <edge id="A0left0" from="A0" to="left0" priority="-1">
        <lane id="A0left0_0" index="0" speed="13.89" length="89.60" width="3.20" shape="89.60,104.80 0.00,104.80"/>
        <lane id="A0left0_1" index="1" speed="13.89" length="89.60" width="3.20" shape="89.60,101.60 0.00,101.60"/>
    </edge>
    <edge id="A1A0" from="A1" to="A0" priority="-1">
        <lane id="A1A0_0" index="0" speed="13.89" length="79.20" width="3.20" shape="95.20,189.60 95.20,110.40"/>
        <lane id="A1A0_1" index="1" speed="13.89" length="79.20" width="3.20" shape="98.40,189.60 98.40,110.40"/>
    </edge>
    <edge id="A1A2" from="A1" to="A2" priority="-1">
        <lane id="A1A2_0" index="0" speed="13.89" length="79.20" width="3.20" shape="104.80,210.40 104.80,289.60"/>
        <lane id="A1A2_1" index="1" speed="13.89" length="79.20" width="3.20" shape="101.60,210.40 101.60,289.60"/>
    </edge>
    <edge id="A1B1" from="A1" to="B1" priority="-1">
        <lane id="A1B1_0" index="0" speed="13.89" length="79.20" width="3.20" shape="110.40,195.20 189.60,195.20"/>
        <lane id="A1B1_1" index="1" speed="13.89" length="79.20" width="3.20" shape="110.40,198.40 189.60,198.40"/>
    </edge>
    <edge id="A1left1" from="A1" to="left1" priority="-1">
        <lane id="A1left1_0" index="0" speed="13.89" length="89.60" width="3.20" shape="89.60,204.80 0.00,204.80"/>
        <lane id="A1left1_1" index="1" speed="13.89" length="89.60" width="3.20" shape="89.60,201.60 0.00,201.60"/>
    </edge>
    <edge id="A2A1" from="A2" to="A1" priority="-1">
        <lane id="A2A1_0" index="0" speed="13.89" length="79.20" width="3.20" shape="95.20,289.60 95.20,210.40"/>
        <lane id="A2A1_1" index="1" speed="13.89" length="79.20" width="3.20" shape="98.40,289.60 98.40,210.40"/>
    </edge>
    <edge id="A2A3" from="A2" to="A3" priority="-1">
        <lane id="A2A3_0" index="0" speed="13.89" length="79.20" width="3.20" shape="104.80,310.40 104.80,389.60"/>
        <lane id="A2A3_1" index="1" speed="13.89" length="79.20" width="3.20" shape="101.60,310.40 101.60,389.60"/>
    </edge>
    <edge id="A2B2" from="A2" to="B2" priority="-1">
        <lane id="A2B2_0" index="0" speed="13.89" length="79.20" width="3.20" shape="110.40,295.20 189.60,295.20"/>
        <lane id="A2B2_1" index="1" speed="13.89" length="79.20" width="3.20" shape="110.40,298.40 189.60,298.40"/>
    </edge>
    <edge id="A2left2" from="A2" to="left2" priority="-1">
        <lane id="A2left2_0" index="0" speed="13.89" length="89.60" width="3.20" shape="89.60,304.80 0.00,304.80"/>
        <lane id="A2left2_1" index="1" speed="13.89" length="89.60" width="3.20" shape="89.60,301.60 0.00,301.60"/>
    </edge>
    <edge id="A3A2" from="A3" to="A2" priority="-1">
        <lane id="A3A2_0" index="0" speed="13.89" length="79.20" width="3.20" shape="95.20,389.60 95.20,310.40"/>
        <lane id="A3A2_1" index="1" speed="13.89" length="79.20" width="3.20" shape="98.40,389.60 98.40,310.40"/>
    </edge>
    <edge id="A3A4" from="A3" to="A4" priority="-1">
        <lane id="A3A4_0" index="0" speed="13.89" length="79.20" width="3.20" shape="104.80,410.40 104.80,489.60"/>
        <lane id="A3A4_1" index="1" speed="13.89" length="79.20" width="3.20" shape="101.60,410.40 101.60,489.60"/>
    </edge>
    <edge id="A3B3" from="A3" to="B3" priority="-1">
        <lane id="A3B3_0" index="0" speed="13.89" length="79.20" width="3.20" shape="110.40,395.20 189.60,395.20"/>
        <lane id="A3B3_1" index="1" speed="13.89" length="79.20" width="3.20" shape="110.40,398.40 189.60,398.40"/>
    </edge>
    <edge id="A3left3" from="A3" to="left3" priority="-1">
        <lane id="A3left3_0" index="0" speed="13.89" length="89.60" width="3.20" shape="89.60,404.80 0.00,404.80"/>
        <lane id="A3left3_1" index="1" speed="13.89" length="89.60" width="3.20" shape="89.60,401.60 0.00,401.60"/>
    </edge>
    <edge id="A4A3" from="A4" to="A3" priority="-1">
        <lane id="A4A3_0" index="0" speed="13.89" length="79.20" width="3.20" shape="95.20,489.60 95.20,410.40"/>
        <lane id="A4A3_1" index="1" speed="13.89" length="79.20" width="3.20" shape="98.40,489.60 98.40,410.40"/>
    </edge>
    <edge id="A4B4" from="A4" to="B4" priority="-1">
        <lane id="A4B4_0" index="0" speed="13.89" length="79.20" width="3.20" shape="110.40,495.20 189.60,495.20"/>
        <lane id="A4B4_1" index="1" speed="13.89" length="79.20" width="3.20" shape="110.40,498.40 189.60,498.40"/>
    </edge>
    <edge id="A4left4" from="A4" to="left4" priority="-1">
        <lane id="A4left4_0" index="0" speed="13.89" length="89.60" width="3.20" shape="89.60,504.80 0.00,504.80"/>
        <lane id="A4left4_1" index="1" speed="13.89" length="89.60" width="3.20" shape="89.60,501.60 0.00,501.60"/>
    </edge>
    <edge id="A4top0" from="A4" to="top0" priority="-1">
        <lane id="A4top0_0" index="0" speed="13.89" length="89.60" width="3.20" shape="104.80,510.40 104.80,600.00"/>
        <lane id="A4top0_1" index="1" speed="13.89" length="89.60" width="3.20" shape="101.60,510.40 101.60,600.00"/>
    </edge>
    <edge id="B0A0" from="B0" to="A0" priority="-1">
        <lane id="B0A0_0" index="0" speed="13.89" length="79.20" width="3.20" shape="189.60,104.80 110.40,104.80"/>
        <lane id="B0A0_1" index="1" speed="13.89" length="79.20" width="3.20" shape="189.60,101.60 110.40,101.60"/>
    </edge>
    <edge id="B0B1" from="B0" to="B1" priority="-1">
        <lane id="B0B1_0" index="0" speed="13.89" length="79.20" width="3.20" shape="204.80,110.40 204.80,189.60"/>
        <lane id="B0B1_1" index="1" speed="13.89" length="79.20" width="3.20" shape="201.60,110.40 201.60,189.60"/>
    </edge>
    <edge id="B0C0" from="B0" to="C0" priority="-1">
        <lane id="B0C0_0" index="0" speed="13.89" length="79.20" width="3.20" shape="210.40,95.20 289.60,95.20"/>
        <lane id="B0C0_1" index="1" speed="13.89" length="79.20" width="3.20" shape="210.40,98.40 289.60,98.40"/>
    </edge>
    <edge id="B0bottom1" from="B0" to="bottom1" priority="-1">
        <lane id="B0bottom1_0" index="0" speed="13.89" length="89.60" width="3.20" shape="195.20,89.60 195.20,0.00"/>
        <lane id="B0bottom1_1" index="1" speed="13.89" length="89.60" width="3.20" shape="198.40,89.60 198.40,0.00"/>
    </edge>
    <edge id="B1A1" from="B1" to="A1" priority="-1">
        <lane id="B1A1_0" index="0" speed="13.89" length="79.20" width="3.20" shape="189.60,204.80 110.40,204.80"/>
        <lane id="B1A1_1" index="1" speed="13.89" length="79.20" width="3.20" shape="189.60,201.60 110.40,201.60"/>
    </edge>
    <edge id="B1B0" from="B1" to="B0" priority="-1">
        <lane id="B1B0_0" index="0" speed="13.89" length="79.20" width="3.20" shape="195.20,189.60 195.20,110.40"/>
        <lane id="B1B0_1" index="1" speed="13.89" length="79.20" width="3.20" shape="198.40,189.60 198.40,110.40"/>
    </edge>
    <edge id="B1B2" from="B1" to="B2" priority="-1">
        <lane id="B1B2_0" index="0" speed="13.89" length="79.20" width="3.20" shape="204.80,210.40 204.80,289.60"/>
        <lane id="B1B2_1" index="1" speed="13.89" length="79.20" width="3.20" shape="201.60,210.40 201.60,289.60"/>
    </edge>
    <edge id="B1C1" from="B1" to="C1" priority="-1">
        <lane id="B1C1_0" index="0" speed="13.89" length="79.20" width="3.20" shape="210.40,195.20 289.60,195.20"/>
        <lane id="B1C1_1" index="1" speed="13.89" length="79.20" width="3.20" shape="210.40,198.40 289.60,198.40"/>
    </edge>
    <edge id="B2A2" from="B2" to="A2" priority="-1">
        <lane id="B2A2_0" index="0" speed="13.89" length="79.20" width="3.20" shape="189.60,304.80 110.40,304.80"/>
        <lane id="B2A2_1" index="1" speed="13.89" length="79.20" width="3.20" shape="189.60,301.60 110.40,301.60"/>
    </edge>
    <edge id="B2B1" from="B2" to="B1" priority="-1">
        <lane id="B2B1_0" index="0" speed="13.89" length="79.20" width="3.20" shape="195.20,289.60 195.20,210.40"/>
        <lane id="B2B1_1" index="1" speed="13.89" length="79.20" width="3.20" shape="198.40,289.60 198.40,210.40"/>
    </edge>
    <edge id="B2B3" from="B2" to="B3" priority="-1">
        <lane id="B2B3_0" index="0" speed="13.89" length="79.20" width="3.20" shape="204.80,310.40 204.80,389.60"/>
        <lane id="B2B3_1" index="1" speed="13.89" length="79.20" width="3.20" shape="201.60,310.40 201.60,389.60"/>
    </edge>
    <edge id="B2C2" from="B2" to="C2" priority="-1">
        <lane id="B2C2_0" index="0" speed="13.89" length="79.20" width="3.20" shape="210.40,295.20 289.60,295.20"/>
        <lane id="B2C2_1" index="1" speed="13.89" length="79.20" width="3.20" shape="210.40,298.40 289.60,298.40"/>
    </edge>
    <edge id="B3A3" from="B3" to="A3" priority="-1">
        <lane id="B3A3_0" index="0" speed="13.89" length="79.20" width="3.20" shape="189.60,404.80 110.40,404.80"/>
        <lane id="B3A3_1" index="1" speed="13.89" length="79.20" width="3.20" shape="189.60,401.60 110.40,401.60"/>
    </edge>
    <edge id="B3B2" from="B3" to="B2" priority="-1">
        <lane id="B3B2_0" index="0" speed="13.89" length="79.20" width="3.20" shape="195.20,389.60 195.20,310.40"/>
        <lane id="B3B2_1" index="1" speed="13.89" length="79.20" width="3.20" shape="198.40,389.60 198.40,310.40"/>
    </edge>
    <edge id="B3B4" from="B3" to="B4" priority="-1">
        <lane id="B3B4_0" index="0" speed="13.89" length="79.20" width="3.20" shape="204.80,410.40 204.80,489.60"/>
        <lane id="B3B4_1" index="1" speed="13.89" length="79.20" width="3.20" shape="201.60,410.40 201.60,489.60"/>
    </edge>
    <edge id="B3C3" from="B3" to="C3" priority="-1">
        <lane id="B3C3_0" index="0" speed="13.89" length="79.20" width="3.20" shape="210.40,395.20 289.60,395.20"/>
        <lane id="B3C3_1" index="1" speed="13.89" length="79.20" width="3.20" shape="210.40,398.40 289.60,398.40"/>
    </edge>
    <edge id="B4A4" from="B4" to="A4" priority="-1">
        <lane id="B4A4_0" index="0" speed="13.89" length="79.20" width="3.20" shape="189.60,504.80 110.40,504.80"/>
        <lane id="B4A4_1" index="1" speed="13.89" length="79.20" width="3.20" shape="189.60,501.60 110.40,501.60"/>
    </edge>
    <edge id="B4B3" from="B4" to="B3" priority="-1">
        <lane id="B4B3_0" index="0" speed="13.89" length="79.20" width="3.20" shape="195.20,489.60 195.20,410.40"/>
        <lane id="B4B3_1" index="1" speed="13.89" length="79.20" width="3.20" shape="198.40,489.60 198.40,410.40"/>
    </edge>
    <edge id="B4C4" from="B4" to="C4" priority="-1">
        <lane id="B4C4_0" index="0" speed="13.89" length="79.20" width="3.20" shape="210.40,495.20 289.60,495.20"/>
        <lane id="B4C4_1" index="1" speed="13.89" length="79.20" width="3.20" shape="210.40,498.40 289.60,498.40"/>
    </edge>
    <edge id="B4top1" from="B4" to="top1" priority="-1">
        <lane id="B4top1_0" index="0" speed="13.89" length="89.60" width="3.20" shape="204.80,510.40 204.80,600.00"/>
        <lane id="B4top1_1" index="1" speed="13.89" length="89.60" width="3.20" shape="201.60,510.40 201.60,600.00"/>
    </edge>
    <edge id="C0B0" from="C0" to="B0" priority="-1">
        <lane id="C0B0_0" index="0" speed="13.89" length="79.20" width="3.20" shape="289.60,104.80 210.40,104.80"/>
        <lane id="C0B0_1" index="1" speed="13.89" length="79.20" width="3.20" shape="289.60,101.60 210.40,101.60"/>
    </edge>
    <edge id="C0C1" from="C0" to="C1" priority="-1">
        <lane id="C0C1_0" index="0" speed="13.89" length="79.20" width="3.20" shape="304.80,110.40 304.80,189.60"/>
        <lane id="C0C1_1" index="1" speed="13.89" length="79.20" width="3.20" shape="301.60,110.40 301.60,189.60"/>
    </edge>
    <edge id="C0D0" from="C0" to="D0" priority="-1">
        <lane id="C0D0_0" index="0" speed="13.89" length="79.20" width="3.20" shape="310.40,95.20 389.60,95.20"/>
        <lane id="C0D0_1" index="1" speed="13.89" length="79.20" width="3.20" shape="310.40,98.40 389.60,98.40"/>
    </edge>
    <edge id="C0bottom2" from="C0" to="bottom2" priority="-1">
        <lane id="C0bottom2_0" index="0" speed="13.89" length="89.60" width="3.20" shape="295.20,89.60 295.20,0.00"/>
        <lane id="C0bottom2_1" index="1" speed="13.89" length="89.60" width="3.20" shape="298.40,89.60 298.40,0.00"/>
    </edge>
    <edge id="C1B1" from="C1" to="B1" priority="-1">
        <lane id="C1B1_0" index="0" speed="13.89" length="79.20" width="3.20" shape="289.60,204.80 210.40,204.80"/>
        <lane id="C1B1_1" index="1" speed="13.89" length="79.20" width="3.20" shape="289.60,201.60 210.40,201.60"/>
    </edge>
    <edge id="C1C0" from="C1" to="C0" priority="-1">
        <lane id="C1C0_0" index="0" speed="13.89" length="79.20" width="3.20" shape="295.20,189.60 295.20,110.40"/>
        <lane id="C1C0_1" index="1" speed="13.89" length="79.20" width="3.20" shape="298.40,189.60 298.40,110.40"/>
    </edge>
    <edge id="C1C2" from="C1" to="C2" priority="-1">
        <lane id="C1C2_0" index="0" speed="13.89" length="79.20" width="3.20" shape="304.80,210.40 304.80,289.60"/>
        <lane id="C1C2_1" index="1" speed="13.89" length="79.20" width="3.20" shape="301.60,210.40 301.60,289.60"/>
    </edge>
    <edge id="C1D1" from="C1" to="D1" priority="-1">
        <lane id="C1D1_0" index="0" speed="13.89" length="79.20" width="3.20" shape="310.40,195.20 389.60,195.20"/>
        <lane id="C1D1_1" index="1" speed="13.89" length="79.20" width="3.20" shape="310.40,198.40 389.60,198.40"/>
    </edge>
    <edge id="C2B2" from="C2" to="B2" priority="-1">
        <lane id="C2B2_0" index="0" speed="13.89" length="79.20" width="3.20" shape="289.60,304.80 210.40,304.80"/>
        <lane id="C2B2_1" index="1" speed="13.89" length="79.20" width="3.20" shape="289.60,301.60 210.40,301.60"/>
    </edge>
    <edge id="C2C1" from="C2" to="C1" priority="-1">
        <lane id="C2C1_0" index="0" speed="13.89" length="79.20" width="3.20" shape="295.20,289.60 295.20,210.40"/>
        <lane id="C2C1_1" index="1" speed="13.89" length="79.20" width="3.20" shape="298.40,289.60 298.40,210.40"/>
    </edge>
    <edge id="C2C3" from="C2" to="C3" priority="-1">
        <lane id="C2C3_0" index="0" speed="13.89" length="79.20" width="3.20" shape="304.80,310.40 304.80,389.60"/>
        <lane id="C2C3_1" index="1" speed="13.89" length="79.20" width="3.20" shape="301.60,310.40 301.60,389.60"/>
    </edge>
    <edge id="C2D2" from="C2" to="D2" priority="-1">
        <lane id="C2D2_0" index="0" speed="13.89" length="79.20" width="3.20" shape="310.40,295.20 389.60,295.20"/>
        <lane id="C2D2_1" index="1" speed="13.89" length="79.20" width="3.20" shape="310.40,298.40 389.60,298.40"/>
    </edge>
    <edge id="C3B3" from="C3" to="B3" priority="-1">
        <lane id="C3B3_0" index="0" speed="13.89" length="79.20" width="3.20" shape="289.60,404.80 210.40,404.80"/>
        <lane id="C3B3_1" index="1" speed="13.89" length="79.20" width="3.20" shape="289.60,401.60 210.40,401.60"/>
    </edge>
    <edge id="C3C2" from="C3" to="C2" priority="-1">
        <lane id="C3C2_0" index="0" speed="13.89" length="79.20" width="3.20" shape="295.20,389.60 295.20,310.40"/>
        <lane id="C3C2_1" index="1" speed="13.89" length="79.20" width="3.20" shape="298.40,389.60 298.40,310.40"/>
    </edge>
    <edge id="C3C4" from="C3" to="C4" priority="-1">
        <lane id="C3C4_0" index="0" speed="13.89" length="79.20" width="3.20" shape="304.80,410.40 304.80,489.60"/>
        <lane id="C3C4_1" index="1" speed="13.89" length="79.20" width="3.20" shape="301.60,410.40 301.60,489.60"/>
    </edge>
    <edge id="C3D3" from="C3" to="D3" priority="-1">
        <lane id="C3D3_0" index="0" speed="13.89" length="79.20" width="3.20" shape="310.40,395.20 389.60,395.20"/>
        <lane id="C3D3_1" index="1" speed="13.89" length="79.20" width="3.20" shape="310.40,398.40 389.60,398.40"/>
    </edge>
    <edge id="C4B4" from="C4" to="B4" priority="-1">
        <lane id="C4B4_0" index="0" speed="13.89" length="79.20" width="3.20" shape="289.60,504.80 210.40,504.80"/>
        <lane id="C4B4_1" index="1" speed="13.89" length="79.20" width="3.20" shape="289.60,501.60 210.40,501.60"/>
    </edge>
    <edge id="C4C3" from="C4" to="C3" priority="-1">
        <lane id="C4C3_0" index="0" speed="13.89" length="79.20" width="3.20" shape="295.20,489.60 295.20,410.40"/>
        <lane id="C4C3_1" index="1" speed="13.89" length="79.20" width="3.20" shape="298.40,489.60 298.40,410.40"/>
    </edge>
    <edge id="C4D4" from="C4" to="D4" priority="-1">
        <lane id="C4D4_0" index="0" speed="13.89" length="79.20" width="3.20" shape="310.40,495.20 389.60,495.20"/>
        <lane id="C4D4_1" index="1" speed="13.89" length="79.20" width="3.20" shape="310.40,498.40 389.60,498.40"/>
    </edge>
    <edge id="C4top2" from="C4" to="top2" priority="-1">
        <lane id="C4top2_0" index="0" speed="13.89" length="89.60" width="3.20" shape="304.80,510.40 304.80,600.00"/>
        <lane id="C4top2_1" index="1" speed="13.89" length="89.60" width="3.20" shape="301.60,510.40 301.60,600.00"/>
    </edge>
    <edge id="D0C0" from="D0" to="C0" priority="-1">
        <lane id="D0C0_0" index="0" speed="13.89" length="79.20" width="3.20" shape="389.60,104.80 310.40,104.80"/>
        <lane id="D0C0_1" index="1" speed="13.89" length="79.20" width="3.20" shape="389.60,101.60 310.40,101.60"/>
    </edge>
    <edge id="D0D1" from="D0" to="D1" priority="-1">
        <lane id="D0D1_0" index="0" speed="13.89" length="79.20" width="3.20" shape="404.80,110.40 404.80,189.60"/>
        <lane id="D0D1_1" index="1" speed="13.89" length="79.20" width="3.20" shape="401.60,110.40 401.60,189.60"/>
    </edge>
    <edge id="D0E0" from="D0" to="E0" priority="-1">
        <lane id="D0E0_0" index="0" speed="13.89" length="79.20" width="3.20" shape="410.40,95.20 489.60,95.20"/>
        <lane id="D0E0_1" index="1" speed="13.89" length="79.20" width="3.20" shape="410.40,98.40 489.60,98.40"/>
    </edge>
    <edge id="D0bottom3" from="D0" to="bottom3" priority="-1">
        <lane id="D0bottom3_0" index="0" speed="13.89" length="89.60" width="3.20" shape="395.20,89.60 395.20,0.00"/>
        <lane id="D0bottom3_1" index="1" speed="13.89" length="89.60" width="3.20" shape="398.40,89.60 398.40,0.00"/>
    </edge>
    <edge id="D1C1" from="D1" to="C1" priority="-1">
        <lane id="D1C1_0" index="0" speed="13.89" length="79.20" width="3.20" shape="389.60,204.80 310.40,204.80"/>
        <lane id="D1C1_1" index="1" speed="13.89" length="79.20" width="3.20" shape="389.60,201.60 310.40,201.60"/>
    </edge>
    <edge id="D1D0" from="D1" to="D0" priority="-1">
        <lane id="D1D0_0" index="0" speed="13.89" length="79.20" width="3.20" shape="395.20,189.60 395.20,110.40"/>
        <lane id="D1D0_1" index="1" speed="13.89" length="79.20" width="3.20" shape="398.40,189.60 398.40,110.40"/>
    </edge>
    <edge id="D1D2" from="D1" to="D2" priority="-1">
        <lane id="D1D2_0" index="0" speed="13.89" length="79.20" width="3.20" shape="404.80,210.40 404.80,289.60"/>
        <lane id="D1D2_1" index="1" speed="13.89" length="79.20" width="3.20" shape="401.60,210.40 401.60,289.60"/>
    </edge>
    <edge id="D1E1" from="D1" to="E1" priority="-1">
        <lane id="D1E1_0" index="0" speed="13.89" length="79.20" width="3.20" shape="410.40,195.20 489.60,195.20"/>
        <lane id="D1E1_1" index="1" speed="13.89" length="79.20" width="3.20" shape="410.40,198.40 489.60,198.40"/>
    </edge>
    <edge id="D2C2" from="D2" to="C2" priority="-1">
        <lane id="D2C2_0" index="0" speed="13.89" length="79.20" width="3.20" shape="389.60,304.80 310.40,304.80"/>
        <lane id="D2C2_1" index="1" speed="13.89" length="79.20" width="3.20" shape="389.60,301.60 310.40,301.60"/>
    </edge>
    <edge id="D2D1" from="D2" to="D1" priority="-1">
        <lane id="D2D1_0" index="0" speed="13.89" length="79.20" width="3.20" shape="395.20,289.60 395.20,210.40"/>
        <lane id="D2D1_1" index="1" speed="13.89" length="79.20" width="3.20" shape="398.40,289.60 398.40,210.40"/>
    </edge>
    <edge id="D2D3" from="D2" to="D3" priority="-1">
        <lane id="D2D3_0" index="0" speed="13.89" length="79.20" width="3.20" shape="404.80,310.40 404.80,389.60"/>
        <lane id="D2D3_1" index="1" speed="13.89" length="79.20" width="3.20" shape="401.60,310.40 401.60,389.60"/>
    </edge>
    <edge id="D2E2" from="D2" to="E2" priority="-1">
        <lane id="D2E2_0" index="0" speed="13.89" length="79.20" width="3.20" shape="410.40,295.20 489.60,295.20"/>
        <lane id="D2E2_1" index="1" speed="13.89" length="79.20" width="3.20" shape="410.40,298.40 489.60,298.40"/>
    </edge>
    <edge id="D3C3" from="D3" to="C3" priority="-1">
        <lane id="D3C3_0" index="0" speed="13.89" length="79.20" width="3.20" shape="389.60,404.80 310.40,404.80"/>
        <lane id="D3C3_1" index="1" speed="13.89" length="79.20" width="3.20" shape="389.60,401.60 310.40,401.60"/>
    </edge>
    <edge id="D3D2" from="D3" to="D2" priority="-1">
        <lane id="D3D2_0" index="0" speed="13.89" length="79.20" width="3.20" shape="395.20,389.60 395.20,310.40"/>
        <lane id="D3D2_1" index="1" speed="13.89" length="79.20" width="3.20" shape="398.40,389.60 398.40,310.40"/>
    </edge>
    <edge id="D3D4" from="D3" to="D4" priority="-1">
        <lane id="D3D4_0" index="0" speed="13.89" length="79.20" width="3.20" shape="404.80,410.40 404.80,489.60"/>
        <lane id="D3D4_1" index="1" speed="13.89" length="79.20" width="3.20" shape="401.60,410.40 401.60,489.60"/>
    </edge>
    <edge id="D3E3" from="D3" to="E3" priority="-1">
        <lane id="D3E3_0" index="0" speed="13.89" length="79.20" width="3.20" shape="410.40,395.20 489.60,395.20"/>
        <lane id="D3E3_1" index="1" speed="13.89" length="79.20" width="3.20" shape="410.40,398.40 489.60,398.40"/>
    </edge>
    <edge id="D4C4" from="D4" to="C4" priority="-1">
        <lane id="D4C4_0" index="0" speed="13.89" length="79.20" width="3.20" shape="389.60,504.80 310.40,504.80"/>
        <lane id="D4C4_1" index="1" speed="13.89" length="79.20" width="3.20" shape="389.60,501.60 310.40,501.60"/>
    </edge>
    <edge id="D4D3" from="D4" to="D3" priority="-1">
        <lane id="D4D3_0" index="0" speed="13.89" length="79.20" width="3.20" shape="395.20,489.60 395.20,410.40"/>
        <lane id="D4D3_1" index="1" speed="13.89" length="79.20" width="3.20" shape="398.40,489.60 398.40,410.40"/>
    </edge>
    <edge id="D4E4" from="D4" to="E4" priority="-1">
        <lane id="D4E4_0" index="0" speed="13.89" length="79.20" width="3.20" shape="410.40,495.20 489.60,495.20"/>
        <lane id="D4E4_1" index="1" speed="13.89" length="79.20" width="3.20" shape="410.40,498.40 489.60,498.40"/>
    </edge>
    <edge id="D4top3" from="D4" to="top3" priority="-1">
        <lane id="D4top3_0" index="0" speed="13.89" length="89.60" width="3.20" shape="404.80,510.40 404.80,600.00"/>
        <lane id="D4top3_1" index="1" speed="13.89" length="89.60" width="3.20" shape="401.60,510.40 401.60,600.00"/>
    </edge>
    <edge id="E0D0" from="E0" to="D0" priority="-1">
        <lane id="E0D0_0" index="0" speed="13.89" length="79.20" width="3.20" shape="489.60,104.80 410.40,104.80"/>
        <lane id="E0D0_1" index="1" speed="13.89" length="79.20" width="3.20" shape="489.60,101.60 410.40,101.60"/>
    </edge>
    <edge id="E0E1" from="E0" to="E1" priority="-1">
        <lane id="E0E1_0" index="0" speed="13.89" length="79.20" width="3.20" shape="504.80,110.40 504.80,189.60"/>
        <lane id="E0E1_1" index="1" speed="13.89" length="79.20" width="3.20" shape="501.60,110.40 501.60,189.60"/>
    </edge>
    <edge id="E0bottom4" from="E0" to="bottom4" priority="-1">
        <lane id="E0bottom4_0" index="0" speed="13.89" length="89.60" width="3.20" shape="495.20,89.60 495.20,0.00"/>
        <lane id="E0bottom4_1" index="1" speed="13.89" length="89.60" width="3.20" shape="498.40,89.60 498.40,0.00"/>
    </edge>
    <edge id="E0right0" from="E0" to="right0" priority="-1">
        <lane id="E0right0_0" index="0" speed="13.89" length="89.60" width="3.20" shape="510.40,95.20 600.00,95.20"/>
        <lane id="E0right0_1" index="1" speed="13.89" length="89.60" width="3.20" shape="510.40,98.40 600.00,98.40"/>
    </edge>
    <edge id="E1D1" from="E1" to="D1" priority="-1">
        <lane id="E1D1_0" index="0" speed="13.89" length="79.20" width="3.20" shape="489.60,204.80 410.40,204.80"/>
        <lane id="E1D1_1" index="1" speed="13.89" length="79.20" width="3.20" shape="489.60,201.60 410.40,201.60"/>
    </edge>
    <edge id="E1E0" from="E1" to="E0" priority="-1">
        <lane id="E1E0_0" index="0" speed="13.89" length="79.20" width="3.20" shape="495.20,189.60 495.20,110.40"/>
        <lane id="E1E0_1" index="1" speed="13.89" length="79.20" width="3.20" shape="498.40,189.60 498.40,110.40"/>
    </edge>
    <edge id="E1E2" from="E1" to="E2" priority="-1">
        <lane id="E1E2_0" index="0" speed="13.89" length="79.20" width="3.20" shape="504.80,210.40 504.80,289.60"/>
        <lane id="E1E2_1" index="1" speed="13.89" length="79.20" width="3.20" shape="501.60,210.40 501.60,289.60"/>
    </edge>
    <edge id="E1right1" from="E1" to="right1" priority="-1">
        <lane id="E1right1_0" index="0" speed="13.89" length="89.60" width="3.20" shape="510.40,195.20 600.00,195.20"/>
        <lane id="E1right1_1" index="1" speed="13.89" length="89.60" width="3.20" shape="510.40,198.40 600.00,198.40"/>
    </edge>
    <edge id="E2D2" from="E2" to="D2" priority="-1">
        <lane id="E2D2_0" index="0" speed="13.89" length="79.20" width="3.20" shape="489.60,304.80 410.40,304.80"/>
        <lane id="E2D2_1" index="1" speed="13.89" length="79.20" width="3.20" shape="489.60,301.60 410.40,301.60"/>
    </edge>
    <edge id="E2E1" from="E2" to="E1" priority="-1">
        <lane id="E2E1_0" index="0" speed="13.89" length="79.20" width="3.20" shape="495.20,289.60 495.20,210.40"/>
        <lane id="E2E1_1" index="1" speed="13.89" length="79.20" width="3.20" shape="498.40,289.60 498.40,210.40"/>
    </edge>
    <edge id="E2E3" from="E2" to="E3" priority="-1">
        <lane id="E2E3_0" index="0" speed="13.89" length="79.20" width="3.20" shape="504.80,310.40 504.80,389.60"/>
        <lane id="E2E3_1" index="1" speed="13.89" length="79.20" width="3.20" shape="501.60,310.40 501.60,389.60"/>
    </edge>
    <edge id="E2right2" from="E2" to="right2" priority="-1">
        <lane id="E2right2_0" index="0" speed="13.89" length="89.60" width="3.20" shape="510.40,295.20 600.00,295.20"/>
        <lane id="E2right2_1" index="1" speed="13.89" length="89.60" width="3.20" shape="510.40,298.40 600.00,298.40"/>
    </edge>
    <edge id="E3D3" from="E3" to="D3" priority="-1">
        <lane id="E3D3_0" index="0" speed="13.89" length="79.20" width="3.20" shape="489.60,404.80 410.40,404.80"/>
        <lane id="E3D3_1" index="1" speed="13.89" length="79.20" width="3.20" shape="489.60,401.60 410.40,401.60"/>
    </edge>
    <edge id="E3E2" from="E3" to="E2" priority="-1">
        <lane id="E3E2_0" index="0" speed="13.89" length="79.20" width="3.20" shape="495.20,389.60 495.20,310.40"/>
        <lane id="E3E2_1" index="1" speed="13.89" length="79.20" width="3.20" shape="498.40,389.60 498.40,310.40"/>
    </edge>
    <edge id="E3E4" from="E3" to="E4" priority="-1">
        <lane id="E3E4_0" index="0" speed="13.89" length="79.20" width="3.20" shape="504.80,410.40 504.80,489.60"/>
        <lane id="E3E4_1" index="1" speed="13.89" length="79.20" width="3.20" shape="501.60,410.40 501.60,489.60"/>
    </edge>
    <edge id="E3right3" from="E3" to="right3" priority="-1">
        <lane id="E3right3_0" index="0" speed="13.89" length="89.60" width="3.20" shape="510.40,395.20 600.00,395.20"/>
        <lane id="E3right3_1" index="1" speed="13.89" length="89.60" width="3.20" shape="510.40,398.40 600.00,398.40"/>
    </edge>
    <edge id="E4D4" from="E4" to="D4" priority="-1">
        <lane id="E4D4_0" index="0" speed="13.89" length="79.20" width="3.20" shape="489.60,504.80 410.40,504.80"/>
        <lane id="E4D4_1" index="1" speed="13.89" length="79.20" width="3.20" shape="489.60,501.60 410.40,501.60"/>
    </edge>
    <edge id="E4E3" from="E4" to="E3" priority="-1">
        <lane id="E4E3_0" index="0" speed="13.89" length="79.20" width="3.20" shape="495.20,489.60 495.20,410.40"/>
        <lane id="E4E3_1" index="1" speed="13.89" length="79.20" width="3.20" shape="498.40,489.60 498.40,410.40"/>
    </edge>
    <edge id="E4right4" from="E4" to="right4" priority="-1">
        <lane id="E4right4_0" index="0" speed="13.89" length="89.60" width="3.20" shape="510.40,495.20 600.00,495.20"/>
        <lane id="E4right4_1" index="1" speed="13.89" length="89.60" width="3.20" shape="510.40,498.40 600.00,498.40"/>
    </edge>
    <edge id="E4top4" from="E4" to="top4" priority="-1">
        <lane id="E4top4_0" index="0" speed="13.89" length="89.60" width="3.20" shape="504.80,510.40 504.80,600.00"/>
        <lane id="E4top4_1" index="1" speed="13.89" length="89.60" width="3.20" shape="501.60,510.40 501.60,600.00"/>
    </edge>
    <edge id="bottom0A0" from="bottom0" to="A0" priority="-1">
        <lane id="bottom0A0_0" index="0" speed="13.89" length="89.60" width="3.20" shape="104.80,0.00 104.80,89.60"/>
        <lane id="bottom0A0_1" index="1" speed="13.89" length="89.60" width="3.20" shape="101.60,0.00 101.60,89.60"/>
    </edge>
    <edge id="bottom1B0" from="bottom1" to="B0" priority="-1">
        <lane id="bottom1B0_0" index="0" speed="13.89" length="89.60" width="3.20" shape="204.80,0.00 204.80,89.60"/>
        <lane id="bottom1B0_1" index="1" speed="13.89" length="89.60" width="3.20" shape="201.60,0.00 201.60,89.60"/>
    </edge>
    <edge id="bottom2C0" from="bottom2" to="C0" priority="-1">
        <lane id="bottom2C0_0" index="0" speed="13.89" length="89.60" width="3.20" shape="304.80,0.00 304.80,89.60"/>
        <lane id="bottom2C0_1" index="1" speed="13.89" length="89.60" width="3.20" shape="301.60,0.00 301.60,89.60"/>
    </edge>
    <edge id="bottom3D0" from="bottom3" to="D0" priority="-1">
        <lane id="bottom3D0_0" index="0" speed="13.89" length="89.60" width="3.20" shape="404.80,0.00 404.80,89.60"/>
        <lane id="bottom3D0_1" index="1" speed="13.89" length="89.60" width="3.20" shape="401.60,0.00 401.60,89.60"/>
    </edge>
    <edge id="bottom4E0" from="bottom4" to="E0" priority="-1">
        <lane id="bottom4E0_0" index="0" speed="13.89" length="89.60" width="3.20" shape="504.80,0.00 504.80,89.60"/>
        <lane id="bottom4E0_1" index="1" speed="13.89" length="89.60" width="3.20" shape="501.60,0.00 501.60,89.60"/>
    </edge>
    <edge id="left0A0" from="left0" to="A0" priority="-1">
        <lane id="left0A0_0" index="0" speed="13.89" length="89.60" width="3.20" shape="0.00,95.20 89.60,95.20"/>
        <lane id="left0A0_1" index="1" speed="13.89" length="89.60" width="3.20" shape="0.00,98.40 89.60,98.40"/>
    </edge>
    <edge id="left1A1" from="left1" to="A1" priority="-1">
        <lane id="left1A1_0" index="0" speed="13.89" length="89.60" width="3.20" shape="0.00,195.20 89.60,195.20"/>
        <lane id="left1A1_1" index="1" speed="13.89" length="89.60" width="3.20" shape="0.00,198.40 89.60,198.40"/>
    </edge>
    <edge id="left2A2" from="left2" to="A2" priority="-1">
        <lane id="left2A2_0" index="0" speed="13.89" length="89.60" width="3.20" shape="0.00,295.20 89.60,295.20"/>
        <lane id="left2A2_1" index="1" speed="13.89" length="89.60" width="3.20" shape="0.00,298.40 89.60,298.40"/>
    </edge>
    <edge id="left3A3" from="left3" to="A3" priority="-1">
        <lane id="left3A3_0" index="0" speed="13.89" length="89.60" width="3.20" shape="0.00,395.20 89.60,395.20"/>
        <lane id="left3A3_1" index="1" speed="13.89" length="89.60" width="3.20" shape="0.00,398.40 89.60,398.40"/>
    </edge>
    <edge id="left4A4" from="left4" to="A4" priority="-1">
        <lane id="left4A4_0" index="0" speed="13.89" length="89.60" width="3.20" shape="0.00,495.20 89.60,495.20"/>
        <lane id="left4A4_1" index="1" speed="13.89" length="89.60" width="3.20" shape="0.00,498.40 89.60,498.40"/>
    </edge>
    <edge id="right0E0" from="right0" to="E0" priority="-1">
        <lane id="right0E0_0" index="0" speed="13.89" length="89.60" width="3.20" shape="600.00,104.80 510.40,104.80"/>
        <lane id="right0E0_1" index="1" speed="13.89" length="89.60" width="3.20" shape="600.00,101.60 510.40,101.60"/>
    </edge>
    <edge id="right1E1" from="right1" to="E1" priority="-1">
        <lane id="right1E1_0" index="0" speed="13.89" length="89.60" width="3.20" shape="600.00,204.80 510.40,204.80"/>
        <lane id="right1E1_1" index="1" speed="13.89" length="89.60" width="3.20" shape="600.00,201.60 510.40,201.60"/>
    </edge>
    <edge id="right2E2" from="right2" to="E2" priority="-1">
        <lane id="right2E2_0" index="0" speed="13.89" length="89.60" width="3.20" shape="600.00,304.80 510.40,304.80"/>
        <lane id="right2E2_1" index="1" speed="13.89" length="89.60" width="3.20" shape="600.00,301.60 510.40,301.60"/>
    </edge>
    <edge id="right3E3" from="right3" to="E3" priority="-1">
        <lane id="right3E3_0" index="0" speed="13.89" length="89.60" width="3.20" shape="600.00,404.80 510.40,404.80"/>
        <lane id="right3E3_1" index="1" speed="13.89" length="89.60" width="3.20" shape="600.00,401.60 510.40,401.60"/>
    </edge>
    <edge id="right4E4" from="right4" to="E4" priority="-1">
        <lane id="right4E4_0" index="0" speed="13.89" length="89.60" width="3.20" shape="600.00,504.80 510.40,504.80"/>
        <lane id="right4E4_1" index="1" speed="13.89" length="89.60" width="3.20" shape="600.00,501.60 510.40,501.60"/>
    </edge>
    <edge id="top0A4" from="top0" to="A4" priority="-1">
        <lane id="top0A4_0" index="0" speed="13.89" length="89.60" width="3.20" shape="95.20,600.00 95.20,510.40"/>
        <lane id="top0A4_1" index="1" speed="13.89" length="89.60" width="3.20" shape="98.40,600.00 98.40,510.40"/>
    </edge>
    <edge id="top1B4" from="top1" to="B4" priority="-1">
        <lane id="top1B4_0" index="0" speed="13.89" length="89.60" width="3.20" shape="195.20,600.00 195.20,510.40"/>
        <lane id="top1B4_1" index="1" speed="13.89" length="89.60" width="3.20" shape="198.40,600.00 198.40,510.40"/>
    </edge>
    <edge id="top2C4" from="top2" to="C4" priority="-1">
        <lane id="top2C4_0" index="0" speed="13.89" length="89.60" width="3.20" shape="295.20,600.00 295.20,510.40"/>
        <lane id="top2C4_1" index="1" speed="13.89" length="89.60" width="3.20" shape="298.40,600.00 298.40,510.40"/>
    </edge>
    <edge id="top3D4" from="top3" to="D4" priority="-1">
        <lane id="top3D4_0" index="0" speed="13.89" length="89.60" width="3.20" shape="395.20,600.00 395.20,510.40"/>
        <lane id="top3D4_1" index="1" speed="13.89" length="89.60" width="3.20" shape="398.40,600.00 398.40,510.40"/>
    </edge>
    <edge id="top4E4" from="top4" to="E4" priority="-1">
        <lane id="top4E4_0" index="0" speed="13.89" length="89.60" width="3.20" shape="495.20,600.00 495.20,510.40"/>
        <lane id="top4E4_1" index="1" speed="13.89" length="89.60" width="3.20" shape="498.40,600.00 498.40,510.40"/>
    </edge>

    <tlLogic id="A0" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyyyrrrrryyyyyrrrrr"/>
        <phase duration="42" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyyyrrrrryyyyy"/>
    </tlLogic>
    <tlLogic id="A1" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyyyrrrrryyyyyrrrrr"/>
        <phase duration="42" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyyyrrrrryyyyy"/>
    </tlLogic>
    <tlLogic id="A2" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyyyrrrrryyyyyrrrrr"/>
        <phase duration="42" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyyyrrrrryyyyy"/>
    </tlLogic>
    <tlLogic id="A3" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyyyrrrrryyyyyrrrrr"/>
        <phase duration="42" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyyyrrrrryyyyy"/>
    </tlLogic>
    <tlLogic id="A4" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyyyrrrrryyyyyrrrrr"/>
        <phase duration="42" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyyyrrrrryyyyy"/>
    </tlLogic>
    <tlLogic id="B0" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyyyrrrrryyyyyrrrrr"/>
        <phase duration="42" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyyyrrrrryyyyy"/>
    </tlLogic>
    <tlLogic id="B1" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyyyrrrrryyyyyrrrrr"/>
        <phase duration="42" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyyyrrrrryyyyy"/>
    </tlLogic>
    <tlLogic id="B2" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyyyrrrrryyyyyrrrrr"/>
        <phase duration="42" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyyyrrrrryyyyy"/>
    </tlLogic>
    <tlLogic id="B3" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyyyrrrrryyyyyrrrrr"/>
        <phase duration="42" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyyyrrrrryyyyy"/>
    </tlLogic>
    <tlLogic id="B4" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyyyrrrrryyyyyrrrrr"/>
        <phase duration="42" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyyyrrrrryyyyy"/>
    </tlLogic>
    <tlLogic id="C0" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyyyrrrrryyyyyrrrrr"/>
        <phase duration="42" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyyyrrrrryyyyy"/>
    </tlLogic>
    <tlLogic id="C1" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyyyrrrrryyyyyrrrrr"/>
        <phase duration="42" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyyyrrrrryyyyy"/>
    </tlLogic>
    <tlLogic id="C2" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyyyrrrrryyyyyrrrrr"/>
        <phase duration="42" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyyyrrrrryyyyy"/>
    </tlLogic>
    <tlLogic id="C3" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyyyrrrrryyyyyrrrrr"/>
        <phase duration="42" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyyyrrrrryyyyy"/>
    </tlLogic>
    <tlLogic id="C4" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyyyrrrrryyyyyrrrrr"/>
        <phase duration="42" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyyyrrrrryyyyy"/>
    </tlLogic>
    <tlLogic id="D0" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyyyrrrrryyyyyrrrrr"/>
        <phase duration="42" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyyyrrrrryyyyy"/>
    </tlLogic>
    <tlLogic id="D1" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyyyrrrrryyyyyrrrrr"/>
        <phase duration="42" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyyyrrrrryyyyy"/>
    </tlLogic>
    <tlLogic id="D2" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyyyrrrrryyyyyrrrrr"/>
        <phase duration="42" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyyyrrrrryyyyy"/>
    </tlLogic>
    <tlLogic id="D3" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyyyrrrrryyyyyrrrrr"/>
        <phase duration="42" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyyyrrrrryyyyy"/>
    </tlLogic>
    <tlLogic id="D4" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyyyrrrrryyyyyrrrrr"/>
        <phase duration="42" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyyyrrrrryyyyy"/>
    </tlLogic>
    <tlLogic id="E0" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyyyrrrrryyyyyrrrrr"/>
        <phase duration="42" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyyyrrrrryyyyy"/>
    </tlLogic>
    <tlLogic id="E1" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyyyrrrrryyyyyrrrrr"/>
        <phase duration="42" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyyyrrrrryyyyy"/>
    </tlLogic>
    <tlLogic id="E2" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyyyrrrrryyyyyrrrrr"/>
        <phase duration="42" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyyyrrrrryyyyy"/>
    </tlLogic>
    <tlLogic id="E3" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyyyrrrrryyyyyrrrrr"/>
        <phase duration="42" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyyyrrrrryyyyy"/>
    </tlLogic>
    <tlLogic id="E4" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyyyrrrrryyyyyrrrrr"/>
        <phase duration="42" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyyyrrrrryyyyy"/>
    </tlLogic>

    <junction id="A0" type="traffic_light" x="100.00" y="100.00" incLanes="A1A0_0 A1A0_1 B0A0_0 B0A0_1 bottom0A0_0 bottom0A0_1 left0A0_0 left0A0_1" intLanes=":A0_0_0 :A0_1_0 :A0_1_1 :A0_20_0 :A0_21_0 :A0_5_0 :A0_6_0 :A0_6_1 :A0_22_0 :A0_23_0 :A0_10_0 :A0_11_0 :A0_11_1 :A0_24_0 :A0_25_0 :A0_15_0 :A0_16_0 :A0_16_1 :A0_26_0 :A0_27_0" shape="93.60,110.40 106.40,110.40 106.84,108.18 107.40,107.40 108.18,106.84 109.18,106.51 110.40,106.40 110.40,93.60 108.18,93.16 107.40,92.60 106.84,91.82 106.51,90.82 106.40,89.60 93.60,89.60 93.16,91.82 92.60,92.60 91.82,93.16 90.82,93.49 89.60,93.60 89.60,106.40 91.82,106.84 92.60,107.40 93.16,108.18 93.49,109.18">
        <request index="0"  response="00000000000000000000" foes="00000000000011000000" cont="0"/>
        <request index="1"  response="01000000000000000000" foes="01111110000111000000" cont="0"/>
        <request index="2"  response="01000000000100000000" foes="01111110000111000000" cont="0"/>
        <request index="3"  response="01000001100100000000" foes="01110001101111000000" cont="1"/>
        <request index="4"  response="01000001100000000000" foes="01000001100000000000" cont="1"/>
        <request index="5"  response="00000001100000000000" foes="00000001100000000000" cont="0"/>
        <request index="6"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="7"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="8"  response="00110011100000001110" foes="00110111100000001110" cont="1"/>
        <request index="9"  response="00110000000000001000" foes="00110000000000001000" cont="1"/>
        <request index="10" response="00000000000000000000" foes="00110000000000000000" cont="0"/>
        <request index="11" response="00000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="12" response="01000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="13" response="01000000000100000110" foes="11110000000111000110" cont="1"/>
        <request index="14" response="00000000000100000110" foes="00000000000100000110" cont="1"/>
        <request index="15" response="00000000000000000110" foes="00000000000000000110" cont="0"/>
        <request index="16" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="17" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="18" response="00000011100011001110" foes="00000011100011011110" cont="1"/>
        <request index="19" response="00000010000011000000" foes="00000010000011000000" cont="1"/>
    </junction>
    <junction id="A1" type="traffic_light" x="100.00" y="200.00" incLanes="A2A1_0 A2A1_1 B1A1_0 B1A1_1 A0A1_0 A0A1_1 left1A1_0 left1A1_1" intLanes=":A1_0_0 :A1_1_0 :A1_1_1 :A1_20_0 :A1_21_0 :A1_5_0 :A1_6_0 :A1_6_1 :A1_22_0 :A1_23_0 :A1_10_0 :A1_11_0 :A1_11_1 :A1_24_0 :A1_25_0 :A1_15_0 :A1_16_0 :A1_16_1 :A1_26_0 :A1_27_0" shape="93.60,210.40 106.40,210.40 106.84,208.18 107.40,207.40 108.18,206.84 109.18,206.51 110.40,206.40 110.40,193.60 108.18,193.16 107.40,192.60 106.84,191.82 106.51,190.82 106.40,189.60 93.60,189.60 93.16,191.82 92.60,192.60 91.82,193.16 90.82,193.49 89.60,193.60 89.60,206.40 91.82,206.84 92.60,207.40 93.16,208.18 93.49,209.18">
        <request index="0"  response="00000000000000000000" foes="00000000000011000000" cont="0"/>
        <request index="1"  response="01000000000000000000" foes="01111110000111000000" cont="0"/>
        <request index="2"  response="01000000000100000000" foes="01111110000111000000" cont="0"/>
        <request index="3"  response="01000001100100000000" foes="01110001101111000000" cont="1"/>
        <request index="4"  response="01000001100000000000" foes="01000001100000000000" cont="1"/>
        <request index="5"  response="00000001100000000000" foes="00000001100000000000" cont="0"/>
        <request index="6"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="7"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="8"  response="00110011100000001110" foes="00110111100000001110" cont="1"/>
        <request index="9"  response="00110000000000001000" foes="00110000000000001000" cont="1"/>
        <request index="10" response="00000000000000000000" foes="00110000000000000000" cont="0"/>
        <request index="11" response="00000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="12" response="01000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="13" response="01000000000100000110" foes="11110000000111000110" cont="1"/>
        <request index="14" response="00000000000100000110" foes="00000000000100000110" cont="1"/>
        <request index="15" response="00000000000000000110" foes="00000000000000000110" cont="0"/>
        <request index="16" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="17" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="18" response="00000011100011001110" foes="00000011100011011110" cont="1"/>
        <request index="19" response="00000010000011000000" foes="00000010000011000000" cont="1"/>
    </junction>
    <junction id="A2" type="traffic_light" x="100.00" y="300.00" incLanes="A3A2_0 A3A2_1 B2A2_0 B2A2_1 A1A2_0 A1A2_1 left2A2_0 left2A2_1" intLanes=":A2_0_0 :A2_1_0 :A2_1_1 :A2_20_0 :A2_21_0 :A2_5_0 :A2_6_0 :A2_6_1 :A2_22_0 :A2_23_0 :A2_10_0 :A2_11_0 :A2_11_1 :A2_24_0 :A2_25_0 :A2_15_0 :A2_16_0 :A2_16_1 :A2_26_0 :A2_27_0" shape="93.60,310.40 106.40,310.40 106.84,308.18 107.40,307.40 108.18,306.84 109.18,306.51 110.40,306.40 110.40,293.60 108.18,293.16 107.40,292.60 106.84,291.82 106.51,290.82 106.40,289.60 93.60,289.60 93.16,291.82 92.60,292.60 91.82,293.16 90.82,293.49 89.60,293.60 89.60,306.40 91.82,306.84 92.60,307.40 93.16,308.18 93.49,309.18">
        <request index="0"  response="00000000000000000000" foes="00000000000011000000" cont="0"/>
        <request index="1"  response="01000000000000000000" foes="01111110000111000000" cont="0"/>
        <request index="2"  response="01000000000100000000" foes="01111110000111000000" cont="0"/>
        <request index="3"  response="01000001100100000000" foes="01110001101111000000" cont="1"/>
        <request index="4"  response="01000001100000000000" foes="01000001100000000000" cont="1"/>
        <request index="5"  response="00000001100000000000" foes="00000001100000000000" cont="0"/>
        <request index="6"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="7"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="8"  response="00110011100000001110" foes="00110111100000001110" cont="1"/>
        <request index="9"  response="00110000000000001000" foes="00110000000000001000" cont="1"/>
        <request index="10" response="00000000000000000000" foes="00110000000000000000" cont="0"/>
        <request index="11" response="00000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="12" response="01000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="13" response="01000000000100000110" foes="11110000000111000110" cont="1"/>
        <request index="14" response="00000000000100000110" foes="00000000000100000110" cont="1"/>
        <request index="15" response="00000000000000000110" foes="00000000000000000110" cont="0"/>
        <request index="16" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="17" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="18" response="00000011100011001110" foes="00000011100011011110" cont="1"/>
        <request index="19" response="00000010000011000000" foes="00000010000011000000" cont="1"/>
    </junction>
    <junction id="A3" type="traffic_light" x="100.00" y="400.00" incLanes="A4A3_0 A4A3_1 B3A3_0 B3A3_1 A2A3_0 A2A3_1 left3A3_0 left3A3_1" intLanes=":A3_0_0 :A3_1_0 :A3_1_1 :A3_20_0 :A3_21_0 :A3_5_0 :A3_6_0 :A3_6_1 :A3_22_0 :A3_23_0 :A3_10_0 :A3_11_0 :A3_11_1 :A3_24_0 :A3_25_0 :A3_15_0 :A3_16_0 :A3_16_1 :A3_26_0 :A3_27_0" shape="93.60,410.40 106.40,410.40 106.84,408.18 107.40,407.40 108.18,406.84 109.18,406.51 110.40,406.40 110.40,393.60 108.18,393.16 107.40,392.60 106.84,391.82 106.51,390.82 106.40,389.60 93.60,389.60 93.16,391.82 92.60,392.60 91.82,393.16 90.82,393.49 89.60,393.60 89.60,406.40 91.82,406.84 92.60,407.40 93.16,408.18 93.49,409.18">
        <request index="0"  response="00000000000000000000" foes="00000000000011000000" cont="0"/>
        <request index="1"  response="01000000000000000000" foes="01111110000111000000" cont="0"/>
        <request index="2"  response="01000000000100000000" foes="01111110000111000000" cont="0"/>
        <request index="3"  response="01000001100100000000" foes="01110001101111000000" cont="1"/>
        <request index="4"  response="01000001100000000000" foes="01000001100000000000" cont="1"/>
        <request index="5"  response="00000001100000000000" foes="00000001100000000000" cont="0"/>
        <request index="6"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="7"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="8"  response="00110011100000001110" foes="00110111100000001110" cont="1"/>
        <request index="9"  response="00110000000000001000" foes="00110000000000001000" cont="1"/>
        <request index="10" response="00000000000000000000" foes="00110000000000000000" cont="0"/>
        <request index="11" response="00000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="12" response="01000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="13" response="01000000000100000110" foes="11110000000111000110" cont="1"/>
        <request index="14" response="00000000000100000110" foes="00000000000100000110" cont="1"/>
        <request index="15" response="00000000000000000110" foes="00000000000000000110" cont="0"/>
        <request index="16" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="17" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="18" response="00000011100011001110" foes="00000011100011011110" cont="1"/>
        <request index="19" response="00000010000011000000" foes="00000010000011000000" cont="1"/>
    </junction>
    <junction id="A4" type="traffic_light" x="100.00" y="500.00" incLanes="top0A4_0 top0A4_1 B4A4_0 B4A4_1 A3A4_0 A3A4_1 left4A4_0 left4A4_1" intLanes=":A4_0_0 :A4_1_0 :A4_1_1 :A4_20_0 :A4_21_0 :A4_5_0 :A4_6_0 :A4_6_1 :A4_22_0 :A4_23_0 :A4_10_0 :A4_11_0 :A4_11_1 :A4_24_0 :A4_25_0 :A4_15_0 :A4_16_0 :A4_16_1 :A4_26_0 :A4_27_0" shape="93.60,510.40 106.40,510.40 106.84,508.18 107.40,507.40 108.18,506.84 109.18,506.51 110.40,506.40 110.40,493.60 108.18,493.16 107.40,492.60 106.84,491.82 106.51,490.82 106.40,489.60 93.60,489.60 93.16,491.82 92.60,492.60 91.82,493.16 90.82,493.49 89.60,493.60 89.60,506.40 91.82,506.84 92.60,507.40 93.16,508.18 93.49,509.18">
        <request index="0"  response="00000000000000000000" foes="00000000000011000000" cont="0"/>
        <request index="1"  response="01000000000000000000" foes="01111110000111000000" cont="0"/>
        <request index="2"  response="01000000000100000000" foes="01111110000111000000" cont="0"/>
        <request index="3"  response="01000001100100000000" foes="01110001101111000000" cont="1"/>
        <request index="4"  response="01000001100000000000" foes="01000001100000000000" cont="1"/>
        <request index="5"  response="00000001100000000000" foes="00000001100000000000" cont="0"/>
        <request index="6"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="7"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="8"  response="00110011100000001110" foes="00110111100000001110" cont="1"/>
        <request index="9"  response="00110000000000001000" foes="00110000000000001000" cont="1"/>
        <request index="10" response="00000000000000000000" foes="00110000000000000000" cont="0"/>
        <request index="11" response="00000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="12" response="01000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="13" response="01000000000100000110" foes="11110000000111000110" cont="1"/>
        <request index="14" response="00000000000100000110" foes="00000000000100000110" cont="1"/>
        <request index="15" response="00000000000000000110" foes="00000000000000000110" cont="0"/>
        <request index="16" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="17" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="18" response="00000011100011001110" foes="00000011100011011110" cont="1"/>
        <request index="19" response="00000010000011000000" foes="00000010000011000000" cont="1"/>
    </junction>
    <junction id="B0" type="traffic_light" x="200.00" y="100.00" incLanes="B1B0_0 B1B0_1 C0B0_0 C0B0_1 bottom1B0_0 bottom1B0_1 A0B0_0 A0B0_1" intLanes=":B0_0_0 :B0_1_0 :B0_1_1 :B0_20_0 :B0_21_0 :B0_5_0 :B0_6_0 :B0_6_1 :B0_22_0 :B0_23_0 :B0_10_0 :B0_11_0 :B0_11_1 :B0_24_0 :B0_25_0 :B0_15_0 :B0_16_0 :B0_16_1 :B0_26_0 :B0_27_0" shape="193.60,110.40 206.40,110.40 206.84,108.18 207.40,107.40 208.18,106.84 209.18,106.51 210.40,106.40 210.40,93.60 208.18,93.16 207.40,92.60 206.84,91.82 206.51,90.82 206.40,89.60 193.60,89.60 193.16,91.82 192.60,92.60 191.82,93.16 190.82,93.49 189.60,93.60 189.60,106.40 191.82,106.84 192.60,107.40 193.16,108.18 193.49,109.18">
        <request index="0"  response="00000000000000000000" foes="00000000000011000000" cont="0"/>
        <request index="1"  response="01000000000000000000" foes="01111110000111000000" cont="0"/>
        <request index="2"  response="01000000000100000000" foes="01111110000111000000" cont="0"/>
        <request index="3"  response="01000001100100000000" foes="01110001101111000000" cont="1"/>
        <request index="4"  response="01000001100000000000" foes="01000001100000000000" cont="1"/>
        <request index="5"  response="00000001100000000000" foes="00000001100000000000" cont="0"/>
        <request index="6"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="7"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="8"  response="00110011100000001110" foes="00110111100000001110" cont="1"/>
        <request index="9"  response="00110000000000001000" foes="00110000000000001000" cont="1"/>
        <request index="10" response="00000000000000000000" foes="00110000000000000000" cont="0"/>
        <request index="11" response="00000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="12" response="01000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="13" response="01000000000100000110" foes="11110000000111000110" cont="1"/>
        <request index="14" response="00000000000100000110" foes="00000000000100000110" cont="1"/>
        <request index="15" response="00000000000000000110" foes="00000000000000000110" cont="0"/>
        <request index="16" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="17" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="18" response="00000011100011001110" foes="00000011100011011110" cont="1"/>
        <request index="19" response="00000010000011000000" foes="00000010000011000000" cont="1"/>
    </junction>
    <junction id="B1" type="traffic_light" x="200.00" y="200.00" incLanes="B2B1_0 B2B1_1 C1B1_0 C1B1_1 B0B1_0 B0B1_1 A1B1_0 A1B1_1" intLanes=":B1_0_0 :B1_1_0 :B1_1_1 :B1_20_0 :B1_21_0 :B1_5_0 :B1_6_0 :B1_6_1 :B1_22_0 :B1_23_0 :B1_10_0 :B1_11_0 :B1_11_1 :B1_24_0 :B1_25_0 :B1_15_0 :B1_16_0 :B1_16_1 :B1_26_0 :B1_27_0" shape="193.60,210.40 206.40,210.40 206.84,208.18 207.40,207.40 208.18,206.84 209.18,206.51 210.40,206.40 210.40,193.60 208.18,193.16 207.40,192.60 206.84,191.82 206.51,190.82 206.40,189.60 193.60,189.60 193.16,191.82 192.60,192.60 191.82,193.16 190.82,193.49 189.60,193.60 189.60,206.40 191.82,206.84 192.60,207.40 193.16,208.18 193.49,209.18">
        <request index="0"  response="00000000000000000000" foes="00000000000011000000" cont="0"/>
        <request index="1"  response="01000000000000000000" foes="01111110000111000000" cont="0"/>
        <request index="2"  response="01000000000100000000" foes="01111110000111000000" cont="0"/>
        <request index="3"  response="01000001100100000000" foes="01110001101111000000" cont="1"/>
        <request index="4"  response="01000001100000000000" foes="01000001100000000000" cont="1"/>
        <request index="5"  response="00000001100000000000" foes="00000001100000000000" cont="0"/>
        <request index="6"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="7"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="8"  response="00110011100000001110" foes="00110111100000001110" cont="1"/>
        <request index="9"  response="00110000000000001000" foes="00110000000000001000" cont="1"/>
        <request index="10" response="00000000000000000000" foes="00110000000000000000" cont="0"/>
        <request index="11" response="00000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="12" response="01000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="13" response="01000000000100000110" foes="11110000000111000110" cont="1"/>
        <request index="14" response="00000000000100000110" foes="00000000000100000110" cont="1"/>
        <request index="15" response="00000000000000000110" foes="00000000000000000110" cont="0"/>
        <request index="16" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="17" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="18" response="00000011100011001110" foes="00000011100011011110" cont="1"/>
        <request index="19" response="00000010000011000000" foes="00000010000011000000" cont="1"/>
    </junction>
    <junction id="B2" type="traffic_light" x="200.00" y="300.00" incLanes="B3B2_0 B3B2_1 C2B2_0 C2B2_1 B1B2_0 B1B2_1 A2B2_0 A2B2_1" intLanes=":B2_0_0 :B2_1_0 :B2_1_1 :B2_20_0 :B2_21_0 :B2_5_0 :B2_6_0 :B2_6_1 :B2_22_0 :B2_23_0 :B2_10_0 :B2_11_0 :B2_11_1 :B2_24_0 :B2_25_0 :B2_15_0 :B2_16_0 :B2_16_1 :B2_26_0 :B2_27_0" shape="193.60,310.40 206.40,310.40 206.84,308.18 207.40,307.40 208.18,306.84 209.18,306.51 210.40,306.40 210.40,293.60 208.18,293.16 207.40,292.60 206.84,291.82 206.51,290.82 206.40,289.60 193.60,289.60 193.16,291.82 192.60,292.60 191.82,293.16 190.82,293.49 189.60,293.60 189.60,306.40 191.82,306.84 192.60,307.40 193.16,308.18 193.49,309.18">
        <request index="0"  response="00000000000000000000" foes="00000000000011000000" cont="0"/>
        <request index="1"  response="01000000000000000000" foes="01111110000111000000" cont="0"/>
        <request index="2"  response="01000000000100000000" foes="01111110000111000000" cont="0"/>
        <request index="3"  response="01000001100100000000" foes="01110001101111000000" cont="1"/>
        <request index="4"  response="01000001100000000000" foes="01000001100000000000" cont="1"/>
        <request index="5"  response="00000001100000000000" foes="00000001100000000000" cont="0"/>
        <request index="6"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="7"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="8"  response="00110011100000001110" foes="00110111100000001110" cont="1"/>
        <request index="9"  response="00110000000000001000" foes="00110000000000001000" cont="1"/>
        <request index="10" response="00000000000000000000" foes="00110000000000000000" cont="0"/>
        <request index="11" response="00000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="12" response="01000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="13" response="01000000000100000110" foes="11110000000111000110" cont="1"/>
        <request index="14" response="00000000000100000110" foes="00000000000100000110" cont="1"/>
        <request index="15" response="00000000000000000110" foes="00000000000000000110" cont="0"/>
        <request index="16" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="17" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="18" response="00000011100011001110" foes="00000011100011011110" cont="1"/>
        <request index="19" response="00000010000011000000" foes="00000010000011000000" cont="1"/>
    </junction>
    <junction id="B3" type="traffic_light" x="200.00" y="400.00" incLanes="B4B3_0 B4B3_1 C3B3_0 C3B3_1 B2B3_0 B2B3_1 A3B3_0 A3B3_1" intLanes=":B3_0_0 :B3_1_0 :B3_1_1 :B3_20_0 :B3_21_0 :B3_5_0 :B3_6_0 :B3_6_1 :B3_22_0 :B3_23_0 :B3_10_0 :B3_11_0 :B3_11_1 :B3_24_0 :B3_25_0 :B3_15_0 :B3_16_0 :B3_16_1 :B3_26_0 :B3_27_0" shape="193.60,410.40 206.40,410.40 206.84,408.18 207.40,407.40 208.18,406.84 209.18,406.51 210.40,406.40 210.40,393.60 208.18,393.16 207.40,392.60 206.84,391.82 206.51,390.82 206.40,389.60 193.60,389.60 193.16,391.82 192.60,392.60 191.82,393.16 190.82,393.49 189.60,393.60 189.60,406.40 191.82,406.84 192.60,407.40 193.16,408.18 193.49,409.18">
        <request index="0"  response="00000000000000000000" foes="00000000000011000000" cont="0"/>
        <request index="1"  response="01000000000000000000" foes="01111110000111000000" cont="0"/>
        <request index="2"  response="01000000000100000000" foes="01111110000111000000" cont="0"/>
        <request index="3"  response="01000001100100000000" foes="01110001101111000000" cont="1"/>
        <request index="4"  response="01000001100000000000" foes="01000001100000000000" cont="1"/>
        <request index="5"  response="00000001100000000000" foes="00000001100000000000" cont="0"/>
        <request index="6"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="7"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="8"  response="00110011100000001110" foes="00110111100000001110" cont="1"/>
        <request index="9"  response="00110000000000001000" foes="00110000000000001000" cont="1"/>
        <request index="10" response="00000000000000000000" foes="00110000000000000000" cont="0"/>
        <request index="11" response="00000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="12" response="01000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="13" response="01000000000100000110" foes="11110000000111000110" cont="1"/>
        <request index="14" response="00000000000100000110" foes="00000000000100000110" cont="1"/>
        <request index="15" response="00000000000000000110" foes="00000000000000000110" cont="0"/>
        <request index="16" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="17" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="18" response="00000011100011001110" foes="00000011100011011110" cont="1"/>
        <request index="19" response="00000010000011000000" foes="00000010000011000000" cont="1"/>
    </junction>
    <junction id="B4" type="traffic_light" x="200.00" y="500.00" incLanes="top1B4_0 top1B4_1 C4B4_0 C4B4_1 B3B4_0 B3B4_1 A4B4_0 A4B4_1" intLanes=":B4_0_0 :B4_1_0 :B4_1_1 :B4_20_0 :B4_21_0 :B4_5_0 :B4_6_0 :B4_6_1 :B4_22_0 :B4_23_0 :B4_10_0 :B4_11_0 :B4_11_1 :B4_24_0 :B4_25_0 :B4_15_0 :B4_16_0 :B4_16_1 :B4_26_0 :B4_27_0" shape="193.60,510.40 206.40,510.40 206.84,508.18 207.40,507.40 208.18,506.84 209.18,506.51 210.40,506.40 210.40,493.60 208.18,493.16 207.40,492.60 206.84,491.82 206.51,490.82 206.40,489.60 193.60,489.60 193.16,491.82 192.60,492.60 191.82,493.16 190.82,493.49 189.60,493.60 189.60,506.40 191.82,506.84 192.60,507.40 193.16,508.18 193.49,509.18">
        <request index="0"  response="00000000000000000000" foes="00000000000011000000" cont="0"/>
        <request index="1"  response="01000000000000000000" foes="01111110000111000000" cont="0"/>
        <request index="2"  response="01000000000100000000" foes="01111110000111000000" cont="0"/>
        <request index="3"  response="01000001100100000000" foes="01110001101111000000" cont="1"/>
        <request index="4"  response="01000001100000000000" foes="01000001100000000000" cont="1"/>
        <request index="5"  response="00000001100000000000" foes="00000001100000000000" cont="0"/>
        <request index="6"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="7"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="8"  response="00110011100000001110" foes="00110111100000001110" cont="1"/>
        <request index="9"  response="00110000000000001000" foes="00110000000000001000" cont="1"/>
        <request index="10" response="00000000000000000000" foes="00110000000000000000" cont="0"/>
        <request index="11" response="00000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="12" response="01000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="13" response="01000000000100000110" foes="11110000000111000110" cont="1"/>
        <request index="14" response="00000000000100000110" foes="00000000000100000110" cont="1"/>
        <request index="15" response="00000000000000000110" foes="00000000000000000110" cont="0"/>
        <request index="16" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="17" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="18" response="00000011100011001110" foes="00000011100011011110" cont="1"/>
        <request index="19" response="00000010000011000000" foes="00000010000011000000" cont="1"/>
    </junction>
    <junction id="C0" type="traffic_light" x="300.00" y="100.00" incLanes="C1C0_0 C1C0_1 D0C0_0 D0C0_1 bottom2C0_0 bottom2C0_1 B0C0_0 B0C0_1" intLanes=":C0_0_0 :C0_1_0 :C0_1_1 :C0_20_0 :C0_21_0 :C0_5_0 :C0_6_0 :C0_6_1 :C0_22_0 :C0_23_0 :C0_10_0 :C0_11_0 :C0_11_1 :C0_24_0 :C0_25_0 :C0_15_0 :C0_16_0 :C0_16_1 :C0_26_0 :C0_27_0" shape="293.60,110.40 306.40,110.40 306.84,108.18 307.40,107.40 308.18,106.84 309.18,106.51 310.40,106.40 310.40,93.60 308.18,93.16 307.40,92.60 306.84,91.82 306.51,90.82 306.40,89.60 293.60,89.60 293.16,91.82 292.60,92.60 291.82,93.16 290.82,93.49 289.60,93.60 289.60,106.40 291.82,106.84 292.60,107.40 293.16,108.18 293.49,109.18">
        <request index="0"  response="00000000000000000000" foes="00000000000011000000" cont="0"/>
        <request index="1"  response="01000000000000000000" foes="01111110000111000000" cont="0"/>
        <request index="2"  response="01000000000100000000" foes="01111110000111000000" cont="0"/>
        <request index="3"  response="01000001100100000000" foes="01110001101111000000" cont="1"/>
        <request index="4"  response="01000001100000000000" foes="01000001100000000000" cont="1"/>
        <request index="5"  response="00000001100000000000" foes="00000001100000000000" cont="0"/>
        <request index="6"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="7"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="8"  response="00110011100000001110" foes="00110111100000001110" cont="1"/>
        <request index="9"  response="00110000000000001000" foes="00110000000000001000" cont="1"/>
        <request index="10" response="00000000000000000000" foes="00110000000000000000" cont="0"/>
        <request index="11" response="00000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="12" response="01000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="13" response="01000000000100000110" foes="11110000000111000110" cont="1"/>
        <request index="14" response="00000000000100000110" foes="00000000000100000110" cont="1"/>
        <request index="15" response="00000000000000000110" foes="00000000000000000110" cont="0"/>
        <request index="16" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="17" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="18" response="00000011100011001110" foes="00000011100011011110" cont="1"/>
        <request index="19" response="00000010000011000000" foes="00000010000011000000" cont="1"/>
    </junction>
    <junction id="C1" type="traffic_light" x="300.00" y="200.00" incLanes="C2C1_0 C2C1_1 D1C1_0 D1C1_1 C0C1_0 C0C1_1 B1C1_0 B1C1_1" intLanes=":C1_0_0 :C1_1_0 :C1_1_1 :C1_20_0 :C1_21_0 :C1_5_0 :C1_6_0 :C1_6_1 :C1_22_0 :C1_23_0 :C1_10_0 :C1_11_0 :C1_11_1 :C1_24_0 :C1_25_0 :C1_15_0 :C1_16_0 :C1_16_1 :C1_26_0 :C1_27_0" shape="293.60,210.40 306.40,210.40 306.84,208.18 307.40,207.40 308.18,206.84 309.18,206.51 310.40,206.40 310.40,193.60 308.18,193.16 307.40,192.60 306.84,191.82 306.51,190.82 306.40,189.60 293.60,189.60 293.16,191.82 292.60,192.60 291.82,193.16 290.82,193.49 289.60,193.60 289.60,206.40 291.82,206.84 292.60,207.40 293.16,208.18 293.49,209.18">
        <request index="0"  response="00000000000000000000" foes="00000000000011000000" cont="0"/>
        <request index="1"  response="01000000000000000000" foes="01111110000111000000" cont="0"/>
        <request index="2"  response="01000000000100000000" foes="01111110000111000000" cont="0"/>
        <request index="3"  response="01000001100100000000" foes="01110001101111000000" cont="1"/>
        <request index="4"  response="01000001100000000000" foes="01000001100000000000" cont="1"/>
        <request index="5"  response="00000001100000000000" foes="00000001100000000000" cont="0"/>
        <request index="6"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="7"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="8"  response="00110011100000001110" foes="00110111100000001110" cont="1"/>
        <request index="9"  response="00110000000000001000" foes="00110000000000001000" cont="1"/>
        <request index="10" response="00000000000000000000" foes="00110000000000000000" cont="0"/>
        <request index="11" response="00000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="12" response="01000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="13" response="01000000000100000110" foes="11110000000111000110" cont="1"/>
        <request index="14" response="00000000000100000110" foes="00000000000100000110" cont="1"/>
        <request index="15" response="00000000000000000110" foes="00000000000000000110" cont="0"/>
        <request index="16" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="17" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="18" response="00000011100011001110" foes="00000011100011011110" cont="1"/>
        <request index="19" response="00000010000011000000" foes="00000010000011000000" cont="1"/>
    </junction>
    <junction id="C2" type="traffic_light" x="300.00" y="300.00" incLanes="C3C2_0 C3C2_1 D2C2_0 D2C2_1 C1C2_0 C1C2_1 B2C2_0 B2C2_1" intLanes=":C2_0_0 :C2_1_0 :C2_1_1 :C2_20_0 :C2_21_0 :C2_5_0 :C2_6_0 :C2_6_1 :C2_22_0 :C2_23_0 :C2_10_0 :C2_11_0 :C2_11_1 :C2_24_0 :C2_25_0 :C2_15_0 :C2_16_0 :C2_16_1 :C2_26_0 :C2_27_0" shape="293.60,310.40 306.40,310.40 306.84,308.18 307.40,307.40 308.18,306.84 309.18,306.51 310.40,306.40 310.40,293.60 308.18,293.16 307.40,292.60 306.84,291.82 306.51,290.82 306.40,289.60 293.60,289.60 293.16,291.82 292.60,292.60 291.82,293.16 290.82,293.49 289.60,293.60 289.60,306.40 291.82,306.84 292.60,307.40 293.16,308.18 293.49,309.18">
        <request index="0"  response="00000000000000000000" foes="00000000000011000000" cont="0"/>
        <request index="1"  response="01000000000000000000" foes="01111110000111000000" cont="0"/>
        <request index="2"  response="01000000000100000000" foes="01111110000111000000" cont="0"/>
        <request index="3"  response="01000001100100000000" foes="01110001101111000000" cont="1"/>
        <request index="4"  response="01000001100000000000" foes="01000001100000000000" cont="1"/>
        <request index="5"  response="00000001100000000000" foes="00000001100000000000" cont="0"/>
        <request index="6"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="7"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="8"  response="00110011100000001110" foes="00110111100000001110" cont="1"/>
        <request index="9"  response="00110000000000001000" foes="00110000000000001000" cont="1"/>
        <request index="10" response="00000000000000000000" foes="00110000000000000000" cont="0"/>
        <request index="11" response="00000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="12" response="01000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="13" response="01000000000100000110" foes="11110000000111000110" cont="1"/>
        <request index="14" response="00000000000100000110" foes="00000000000100000110" cont="1"/>
        <request index="15" response="00000000000000000110" foes="00000000000000000110" cont="0"/>
        <request index="16" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="17" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="18" response="00000011100011001110" foes="00000011100011011110" cont="1"/>
        <request index="19" response="00000010000011000000" foes="00000010000011000000" cont="1"/>
    </junction>
    <junction id="C3" type="traffic_light" x="300.00" y="400.00" incLanes="C4C3_0 C4C3_1 D3C3_0 D3C3_1 C2C3_0 C2C3_1 B3C3_0 B3C3_1" intLanes=":C3_0_0 :C3_1_0 :C3_1_1 :C3_20_0 :C3_21_0 :C3_5_0 :C3_6_0 :C3_6_1 :C3_22_0 :C3_23_0 :C3_10_0 :C3_11_0 :C3_11_1 :C3_24_0 :C3_25_0 :C3_15_0 :C3_16_0 :C3_16_1 :C3_26_0 :C3_27_0" shape="293.60,410.40 306.40,410.40 306.84,408.18 307.40,407.40 308.18,406.84 309.18,406.51 310.40,406.40 310.40,393.60 308.18,393.16 307.40,392.60 306.84,391.82 306.51,390.82 306.40,389.60 293.60,389.60 293.16,391.82 292.60,392.60 291.82,393.16 290.82,393.49 289.60,393.60 289.60,406.40 291.82,406.84 292.60,407.40 293.16,408.18 293.49,409.18">
        <request index="0"  response="00000000000000000000" foes="00000000000011000000" cont="0"/>
        <request index="1"  response="01000000000000000000" foes="01111110000111000000" cont="0"/>
        <request index="2"  response="01000000000100000000" foes="01111110000111000000" cont="0"/>
        <request index="3"  response="01000001100100000000" foes="01110001101111000000" cont="1"/>
        <request index="4"  response="01000001100000000000" foes="01000001100000000000" cont="1"/>
        <request index="5"  response="00000001100000000000" foes="00000001100000000000" cont="0"/>
        <request index="6"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="7"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="8"  response="00110011100000001110" foes="00110111100000001110" cont="1"/>
        <request index="9"  response="00110000000000001000" foes="00110000000000001000" cont="1"/>
        <request index="10" response="00000000000000000000" foes="00110000000000000000" cont="0"/>
        <request index="11" response="00000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="12" response="01000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="13" response="01000000000100000110" foes="11110000000111000110" cont="1"/>
        <request index="14" response="00000000000100000110" foes="00000000000100000110" cont="1"/>
        <request index="15" response="00000000000000000110" foes="00000000000000000110" cont="0"/>
        <request index="16" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="17" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="18" response="00000011100011001110" foes="00000011100011011110" cont="1"/>
        <request index="19" response="00000010000011000000" foes="00000010000011000000" cont="1"/>
    </junction>
    <junction id="C4" type="traffic_light" x="300.00" y="500.00" incLanes="top2C4_0 top2C4_1 D4C4_0 D4C4_1 C3C4_0 C3C4_1 B4C4_0 B4C4_1" intLanes=":C4_0_0 :C4_1_0 :C4_1_1 :C4_20_0 :C4_21_0 :C4_5_0 :C4_6_0 :C4_6_1 :C4_22_0 :C4_23_0 :C4_10_0 :C4_11_0 :C4_11_1 :C4_24_0 :C4_25_0 :C4_15_0 :C4_16_0 :C4_16_1 :C4_26_0 :C4_27_0" shape="293.60,510.40 306.40,510.40 306.84,508.18 307.40,507.40 308.18,506.84 309.18,506.51 310.40,506.40 310.40,493.60 308.18,493.16 307.40,492.60 306.84,491.82 306.51,490.82 306.40,489.60 293.60,489.60 293.16,491.82 292.60,492.60 291.82,493.16 290.82,493.49 289.60,493.60 289.60,506.40 291.82,506.84 292.60,507.40 293.16,508.18 293.49,509.18">
        <request index="0"  response="00000000000000000000" foes="00000000000011000000" cont="0"/>
        <request index="1"  response="01000000000000000000" foes="01111110000111000000" cont="0"/>
        <request index="2"  response="01000000000100000000" foes="01111110000111000000" cont="0"/>
        <request index="3"  response="01000001100100000000" foes="01110001101111000000" cont="1"/>
        <request index="4"  response="01000001100000000000" foes="01000001100000000000" cont="1"/>
        <request index="5"  response="00000001100000000000" foes="00000001100000000000" cont="0"/>
        <request index="6"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="7"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="8"  response="00110011100000001110" foes="00110111100000001110" cont="1"/>
        <request index="9"  response="00110000000000001000" foes="00110000000000001000" cont="1"/>
        <request index="10" response="00000000000000000000" foes="00110000000000000000" cont="0"/>
        <request index="11" response="00000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="12" response="01000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="13" response="01000000000100000110" foes="11110000000111000110" cont="1"/>
        <request index="14" response="00000000000100000110" foes="00000000000100000110" cont="1"/>
        <request index="15" response="00000000000000000110" foes="00000000000000000110" cont="0"/>
        <request index="16" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="17" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="18" response="00000011100011001110" foes="00000011100011011110" cont="1"/>
        <request index="19" response="00000010000011000000" foes="00000010000011000000" cont="1"/>
    </junction>
    <junction id="D0" type="traffic_light" x="400.00" y="100.00" incLanes="D1D0_0 D1D0_1 E0D0_0 E0D0_1 bottom3D0_0 bottom3D0_1 C0D0_0 C0D0_1" intLanes=":D0_0_0 :D0_1_0 :D0_1_1 :D0_20_0 :D0_21_0 :D0_5_0 :D0_6_0 :D0_6_1 :D0_22_0 :D0_23_0 :D0_10_0 :D0_11_0 :D0_11_1 :D0_24_0 :D0_25_0 :D0_15_0 :D0_16_0 :D0_16_1 :D0_26_0 :D0_27_0" shape="393.60,110.40 406.40,110.40 406.84,108.18 407.40,107.40 408.18,106.84 409.18,106.51 410.40,106.40 410.40,93.60 408.18,93.16 407.40,92.60 406.84,91.82 406.51,90.82 406.40,89.60 393.60,89.60 393.16,91.82 392.60,92.60 391.82,93.16 390.82,93.49 389.60,93.60 389.60,106.40 391.82,106.84 392.60,107.40 393.16,108.18 393.49,109.18">
        <request index="0"  response="00000000000000000000" foes="00000000000011000000" cont="0"/>
        <request index="1"  response="01000000000000000000" foes="01111110000111000000" cont="0"/>
        <request index="2"  response="01000000000100000000" foes="01111110000111000000" cont="0"/>
        <request index="3"  response="01000001100100000000" foes="01110001101111000000" cont="1"/>
        <request index="4"  response="01000001100000000000" foes="01000001100000000000" cont="1"/>
        <request index="5"  response="00000001100000000000" foes="00000001100000000000" cont="0"/>
        <request index="6"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="7"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="8"  response="00110011100000001110" foes="00110111100000001110" cont="1"/>
        <request index="9"  response="00110000000000001000" foes="00110000000000001000" cont="1"/>
        <request index="10" response="00000000000000000000" foes="00110000000000000000" cont="0"/>
        <request index="11" response="00000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="12" response="01000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="13" response="01000000000100000110" foes="11110000000111000110" cont="1"/>
        <request index="14" response="00000000000100000110" foes="00000000000100000110" cont="1"/>
        <request index="15" response="00000000000000000110" foes="00000000000000000110" cont="0"/>
        <request index="16" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="17" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="18" response="00000011100011001110" foes="00000011100011011110" cont="1"/>
        <request index="19" response="00000010000011000000" foes="00000010000011000000" cont="1"/>
    </junction>
    <junction id="D1" type="traffic_light" x="400.00" y="200.00" incLanes="D2D1_0 D2D1_1 E1D1_0 E1D1_1 D0D1_0 D0D1_1 C1D1_0 C1D1_1" intLanes=":D1_0_0 :D1_1_0 :D1_1_1 :D1_20_0 :D1_21_0 :D1_5_0 :D1_6_0 :D1_6_1 :D1_22_0 :D1_23_0 :D1_10_0 :D1_11_0 :D1_11_1 :D1_24_0 :D1_25_0 :D1_15_0 :D1_16_0 :D1_16_1 :D1_26_0 :D1_27_0" shape="393.60,210.40 406.40,210.40 406.84,208.18 407.40,207.40 408.18,206.84 409.18,206.51 410.40,206.40 410.40,193.60 408.18,193.16 407.40,192.60 406.84,191.82 406.51,190.82 406.40,189.60 393.60,189.60 393.16,191.82 392.60,192.60 391.82,193.16 390.82,193.49 389.60,193.60 389.60,206.40 391.82,206.84 392.60,207.40 393.16,208.18 393.49,209.18">
        <request index="0"  response="00000000000000000000" foes="00000000000011000000" cont="0"/>
        <request index="1"  response="01000000000000000000" foes="01111110000111000000" cont="0"/>
        <request index="2"  response="01000000000100000000" foes="01111110000111000000" cont="0"/>
        <request index="3"  response="01000001100100000000" foes="01110001101111000000" cont="1"/>
        <request index="4"  response="01000001100000000000" foes="01000001100000000000" cont="1"/>
        <request index="5"  response="00000001100000000000" foes="00000001100000000000" cont="0"/>
        <request index="6"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="7"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="8"  response="00110011100000001110" foes="00110111100000001110" cont="1"/>
        <request index="9"  response="00110000000000001000" foes="00110000000000001000" cont="1"/>
        <request index="10" response="00000000000000000000" foes="00110000000000000000" cont="0"/>
        <request index="11" response="00000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="12" response="01000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="13" response="01000000000100000110" foes="11110000000111000110" cont="1"/>
        <request index="14" response="00000000000100000110" foes="00000000000100000110" cont="1"/>
        <request index="15" response="00000000000000000110" foes="00000000000000000110" cont="0"/>
        <request index="16" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="17" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="18" response="00000011100011001110" foes="00000011100011011110" cont="1"/>
        <request index="19" response="00000010000011000000" foes="00000010000011000000" cont="1"/>
    </junction>
    <junction id="D2" type="traffic_light" x="400.00" y="300.00" incLanes="D3D2_0 D3D2_1 E2D2_0 E2D2_1 D1D2_0 D1D2_1 C2D2_0 C2D2_1" intLanes=":D2_0_0 :D2_1_0 :D2_1_1 :D2_20_0 :D2_21_0 :D2_5_0 :D2_6_0 :D2_6_1 :D2_22_0 :D2_23_0 :D2_10_0 :D2_11_0 :D2_11_1 :D2_24_0 :D2_25_0 :D2_15_0 :D2_16_0 :D2_16_1 :D2_26_0 :D2_27_0" shape="393.60,310.40 406.40,310.40 406.84,308.18 407.40,307.40 408.18,306.84 409.18,306.51 410.40,306.40 410.40,293.60 408.18,293.16 407.40,292.60 406.84,291.82 406.51,290.82 406.40,289.60 393.60,289.60 393.16,291.82 392.60,292.60 391.82,293.16 390.82,293.49 389.60,293.60 389.60,306.40 391.82,306.84 392.60,307.40 393.16,308.18 393.49,309.18">
        <request index="0"  response="00000000000000000000" foes="00000000000011000000" cont="0"/>
        <request index="1"  response="01000000000000000000" foes="01111110000111000000" cont="0"/>
        <request index="2"  response="01000000000100000000" foes="01111110000111000000" cont="0"/>
        <request index="3"  response="01000001100100000000" foes="01110001101111000000" cont="1"/>
        <request index="4"  response="01000001100000000000" foes="01000001100000000000" cont="1"/>
        <request index="5"  response="00000001100000000000" foes="00000001100000000000" cont="0"/>
        <request index="6"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="7"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="8"  response="00110011100000001110" foes="00110111100000001110" cont="1"/>
        <request index="9"  response="00110000000000001000" foes="00110000000000001000" cont="1"/>
        <request index="10" response="00000000000000000000" foes="00110000000000000000" cont="0"/>
        <request index="11" response="00000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="12" response="01000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="13" response="01000000000100000110" foes="11110000000111000110" cont="1"/>
        <request index="14" response="00000000000100000110" foes="00000000000100000110" cont="1"/>
        <request index="15" response="00000000000000000110" foes="00000000000000000110" cont="0"/>
        <request index="16" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="17" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="18" response="00000011100011001110" foes="00000011100011011110" cont="1"/>
        <request index="19" response="00000010000011000000" foes="00000010000011000000" cont="1"/>
    </junction>
    <junction id="D3" type="traffic_light" x="400.00" y="400.00" incLanes="D4D3_0 D4D3_1 E3D3_0 E3D3_1 D2D3_0 D2D3_1 C3D3_0 C3D3_1" intLanes=":D3_0_0 :D3_1_0 :D3_1_1 :D3_20_0 :D3_21_0 :D3_5_0 :D3_6_0 :D3_6_1 :D3_22_0 :D3_23_0 :D3_10_0 :D3_11_0 :D3_11_1 :D3_24_0 :D3_25_0 :D3_15_0 :D3_16_0 :D3_16_1 :D3_26_0 :D3_27_0" shape="393.60,410.40 406.40,410.40 406.84,408.18 407.40,407.40 408.18,406.84 409.18,406.51 410.40,406.40 410.40,393.60 408.18,393.16 407.40,392.60 406.84,391.82 406.51,390.82 406.40,389.60 393.60,389.60 393.16,391.82 392.60,392.60 391.82,393.16 390.82,393.49 389.60,393.60 389.60,406.40 391.82,406.84 392.60,407.40 393.16,408.18 393.49,409.18">
        <request index="0"  response="00000000000000000000" foes="00000000000011000000" cont="0"/>
        <request index="1"  response="01000000000000000000" foes="01111110000111000000" cont="0"/>
        <request index="2"  response="01000000000100000000" foes="01111110000111000000" cont="0"/>
        <request index="3"  response="01000001100100000000" foes="01110001101111000000" cont="1"/>
        <request index="4"  response="01000001100000000000" foes="01000001100000000000" cont="1"/>
        <request index="5"  response="00000001100000000000" foes="00000001100000000000" cont="0"/>
        <request index="6"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="7"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="8"  response="00110011100000001110" foes="00110111100000001110" cont="1"/>
        <request index="9"  response="00110000000000001000" foes="00110000000000001000" cont="1"/>
        <request index="10" response="00000000000000000000" foes="00110000000000000000" cont="0"/>
        <request index="11" response="00000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="12" response="01000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="13" response="01000000000100000110" foes="11110000000111000110" cont="1"/>
        <request index="14" response="00000000000100000110" foes="00000000000100000110" cont="1"/>
        <request index="15" response="00000000000000000110" foes="00000000000000000110" cont="0"/>
        <request index="16" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="17" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="18" response="00000011100011001110" foes="00000011100011011110" cont="1"/>
        <request index="19" response="00000010000011000000" foes="00000010000011000000" cont="1"/>
    </junction>
    <junction id="D4" type="traffic_light" x="400.00" y="500.00" incLanes="top3D4_0 top3D4_1 E4D4_0 E4D4_1 D3D4_0 D3D4_1 C4D4_0 C4D4_1" intLanes=":D4_0_0 :D4_1_0 :D4_1_1 :D4_20_0 :D4_21_0 :D4_5_0 :D4_6_0 :D4_6_1 :D4_22_0 :D4_23_0 :D4_10_0 :D4_11_0 :D4_11_1 :D4_24_0 :D4_25_0 :D4_15_0 :D4_16_0 :D4_16_1 :D4_26_0 :D4_27_0" shape="393.60,510.40 406.40,510.40 406.84,508.18 407.40,507.40 408.18,506.84 409.18,506.51 410.40,506.40 410.40,493.60 408.18,493.16 407.40,492.60 406.84,491.82 406.51,490.82 406.40,489.60 393.60,489.60 393.16,491.82 392.60,492.60 391.82,493.16 390.82,493.49 389.60,493.60 389.60,506.40 391.82,506.84 392.60,507.40 393.16,508.18 393.49,509.18">
        <request index="0"  response="00000000000000000000" foes="00000000000011000000" cont="0"/>
        <request index="1"  response="01000000000000000000" foes="01111110000111000000" cont="0"/>
        <request index="2"  response="01000000000100000000" foes="01111110000111000000" cont="0"/>
        <request index="3"  response="01000001100100000000" foes="01110001101111000000" cont="1"/>
        <request index="4"  response="01000001100000000000" foes="01000001100000000000" cont="1"/>
        <request index="5"  response="00000001100000000000" foes="00000001100000000000" cont="0"/>
        <request index="6"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="7"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="8"  response="00110011100000001110" foes="00110111100000001110" cont="1"/>
        <request index="9"  response="00110000000000001000" foes="00110000000000001000" cont="1"/>
        <request index="10" response="00000000000000000000" foes="00110000000000000000" cont="0"/>
        <request index="11" response="00000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="12" response="01000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="13" response="01000000000100000110" foes="11110000000111000110" cont="1"/>
        <request index="14" response="00000000000100000110" foes="00000000000100000110" cont="1"/>
        <request index="15" response="00000000000000000110" foes="00000000000000000110" cont="0"/>
        <request index="16" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="17" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="18" response="00000011100011001110" foes="00000011100011011110" cont="1"/>
        <request index="19" response="00000010000011000000" foes="00000010000011000000" cont="1"/>
    </junction>
    <junction id="E0" type="traffic_light" x="500.00" y="100.00" incLanes="E1E0_0 E1E0_1 right0E0_0 right0E0_1 bottom4E0_0 bottom4E0_1 D0E0_0 D0E0_1" intLanes=":E0_0_0 :E0_1_0 :E0_1_1 :E0_20_0 :E0_21_0 :E0_5_0 :E0_6_0 :E0_6_1 :E0_22_0 :E0_23_0 :E0_10_0 :E0_11_0 :E0_11_1 :E0_24_0 :E0_25_0 :E0_15_0 :E0_16_0 :E0_16_1 :E0_26_0 :E0_27_0" shape="493.60,110.40 506.40,110.40 506.84,108.18 507.40,107.40 508.18,106.84 509.18,106.51 510.40,106.40 510.40,93.60 508.18,93.16 507.40,92.60 506.84,91.82 506.51,90.82 506.40,89.60 493.60,89.60 493.16,91.82 492.60,92.60 491.82,93.16 490.82,93.49 489.60,93.60 489.60,106.40 491.82,106.84 492.60,107.40 493.16,108.18 493.49,109.18">
        <request index="0"  response="00000000000000000000" foes="00000000000011000000" cont="0"/>
        <request index="1"  response="01000000000000000000" foes="01111110000111000000" cont="0"/>
        <request index="2"  response="01000000000100000000" foes="01111110000111000000" cont="0"/>
        <request index="3"  response="01000001100100000000" foes="01110001101111000000" cont="1"/>
        <request index="4"  response="01000001100000000000" foes="01000001100000000000" cont="1"/>
        <request index="5"  response="00000001100000000000" foes="00000001100000000000" cont="0"/>
        <request index="6"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="7"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="8"  response="00110011100000001110" foes="00110111100000001110" cont="1"/>
        <request index="9"  response="00110000000000001000" foes="00110000000000001000" cont="1"/>
        <request index="10" response="00000000000000000000" foes="00110000000000000000" cont="0"/>
        <request index="11" response="00000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="12" response="01000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="13" response="01000000000100000110" foes="11110000000111000110" cont="1"/>
        <request index="14" response="00000000000100000110" foes="00000000000100000110" cont="1"/>
        <request index="15" response="00000000000000000110" foes="00000000000000000110" cont="0"/>
        <request index="16" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="17" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="18" response="00000011100011001110" foes="00000011100011011110" cont="1"/>
        <request index="19" response="00000010000011000000" foes="00000010000011000000" cont="1"/>
    </junction>
    <junction id="E1" type="traffic_light" x="500.00" y="200.00" incLanes="E2E1_0 E2E1_1 right1E1_0 right1E1_1 E0E1_0 E0E1_1 D1E1_0 D1E1_1" intLanes=":E1_0_0 :E1_1_0 :E1_1_1 :E1_20_0 :E1_21_0 :E1_5_0 :E1_6_0 :E1_6_1 :E1_22_0 :E1_23_0 :E1_10_0 :E1_11_0 :E1_11_1 :E1_24_0 :E1_25_0 :E1_15_0 :E1_16_0 :E1_16_1 :E1_26_0 :E1_27_0" shape="493.60,210.40 506.40,210.40 506.84,208.18 507.40,207.40 508.18,206.84 509.18,206.51 510.40,206.40 510.40,193.60 508.18,193.16 507.40,192.60 506.84,191.82 506.51,190.82 506.40,189.60 493.60,189.60 493.16,191.82 492.60,192.60 491.82,193.16 490.82,193.49 489.60,193.60 489.60,206.40 491.82,206.84 492.60,207.40 493.16,208.18 493.49,209.18">
        <request index="0"  response="00000000000000000000" foes="00000000000011000000" cont="0"/>
        <request index="1"  response="01000000000000000000" foes="01111110000111000000" cont="0"/>
        <request index="2"  response="01000000000100000000" foes="01111110000111000000" cont="0"/>
        <request index="3"  response="01000001100100000000" foes="01110001101111000000" cont="1"/>
        <request index="4"  response="01000001100000000000" foes="01000001100000000000" cont="1"/>
        <request index="5"  response="00000001100000000000" foes="00000001100000000000" cont="0"/>
        <request index="6"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="7"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="8"  response="00110011100000001110" foes="00110111100000001110" cont="1"/>
        <request index="9"  response="00110000000000001000" foes="00110000000000001000" cont="1"/>
        <request index="10" response="00000000000000000000" foes="00110000000000000000" cont="0"/>
        <request index="11" response="00000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="12" response="01000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="13" response="01000000000100000110" foes="11110000000111000110" cont="1"/>
        <request index="14" response="00000000000100000110" foes="00000000000100000110" cont="1"/>
        <request index="15" response="00000000000000000110" foes="00000000000000000110" cont="0"/>
        <request index="16" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="17" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="18" response="00000011100011001110" foes="00000011100011011110" cont="1"/>
        <request index="19" response="00000010000011000000" foes="00000010000011000000" cont="1"/>
    </junction>
    <junction id="E2" type="traffic_light" x="500.00" y="300.00" incLanes="E3E2_0 E3E2_1 right2E2_0 right2E2_1 E1E2_0 E1E2_1 D2E2_0 D2E2_1" intLanes=":E2_0_0 :E2_1_0 :E2_1_1 :E2_20_0 :E2_21_0 :E2_5_0 :E2_6_0 :E2_6_1 :E2_22_0 :E2_23_0 :E2_10_0 :E2_11_0 :E2_11_1 :E2_24_0 :E2_25_0 :E2_15_0 :E2_16_0 :E2_16_1 :E2_26_0 :E2_27_0" shape="493.60,310.40 506.40,310.40 506.84,308.18 507.40,307.40 508.18,306.84 509.18,306.51 510.40,306.40 510.40,293.60 508.18,293.16 507.40,292.60 506.84,291.82 506.51,290.82 506.40,289.60 493.60,289.60 493.16,291.82 492.60,292.60 491.82,293.16 490.82,293.49 489.60,293.60 489.60,306.40 491.82,306.84 492.60,307.40 493.16,308.18 493.49,309.18">
        <request index="0"  response="00000000000000000000" foes="00000000000011000000" cont="0"/>
        <request index="1"  response="01000000000000000000" foes="01111110000111000000" cont="0"/>
        <request index="2"  response="01000000000100000000" foes="01111110000111000000" cont="0"/>
        <request index="3"  response="01000001100100000000" foes="01110001101111000000" cont="1"/>
        <request index="4"  response="01000001100000000000" foes="01000001100000000000" cont="1"/>
        <request index="5"  response="00000001100000000000" foes="00000001100000000000" cont="0"/>
        <request index="6"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="7"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="8"  response="00110011100000001110" foes="00110111100000001110" cont="1"/>
        <request index="9"  response="00110000000000001000" foes="00110000000000001000" cont="1"/>
        <request index="10" response="00000000000000000000" foes="00110000000000000000" cont="0"/>
        <request index="11" response="00000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="12" response="01000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="13" response="01000000000100000110" foes="11110000000111000110" cont="1"/>
        <request index="14" response="00000000000100000110" foes="00000000000100000110" cont="1"/>
        <request index="15" response="00000000000000000110" foes="00000000000000000110" cont="0"/>
        <request index="16" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="17" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="18" response="00000011100011001110" foes="00000011100011011110" cont="1"/>
        <request index="19" response="00000010000011000000" foes="00000010000011000000" cont="1"/>
    </junction>
    <junction id="E3" type="traffic_light" x="500.00" y="400.00" incLanes="E4E3_0 E4E3_1 right3E3_0 right3E3_1 E2E3_0 E2E3_1 D3E3_0 D3E3_1" intLanes=":E3_0_0 :E3_1_0 :E3_1_1 :E3_20_0 :E3_21_0 :E3_5_0 :E3_6_0 :E3_6_1 :E3_22_0 :E3_23_0 :E3_10_0 :E3_11_0 :E3_11_1 :E3_24_0 :E3_25_0 :E3_15_0 :E3_16_0 :E3_16_1 :E3_26_0 :E3_27_0" shape="493.60,410.40 506.40,410.40 506.84,408.18 507.40,407.40 508.18,406.84 509.18,406.51 510.40,406.40 510.40,393.60 508.18,393.16 507.40,392.60 506.84,391.82 506.51,390.82 506.40,389.60 493.60,389.60 493.16,391.82 492.60,392.60 491.82,393.16 490.82,393.49 489.60,393.60 489.60,406.40 491.82,406.84 492.60,407.40 493.16,408.18 493.49,409.18">
        <request index="0"  response="00000000000000000000" foes="00000000000011000000" cont="0"/>
        <request index="1"  response="01000000000000000000" foes="01111110000111000000" cont="0"/>
        <request index="2"  response="01000000000100000000" foes="01111110000111000000" cont="0"/>
        <request index="3"  response="01000001100100000000" foes="01110001101111000000" cont="1"/>
        <request index="4"  response="01000001100000000000" foes="01000001100000000000" cont="1"/>
        <request index="5"  response="00000001100000000000" foes="00000001100000000000" cont="0"/>
        <request index="6"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="7"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="8"  response="00110011100000001110" foes="00110111100000001110" cont="1"/>
        <request index="9"  response="00110000000000001000" foes="00110000000000001000" cont="1"/>
        <request index="10" response="00000000000000000000" foes="00110000000000000000" cont="0"/>
        <request index="11" response="00000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="12" response="01000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="13" response="01000000000100000110" foes="11110000000111000110" cont="1"/>
        <request index="14" response="00000000000100000110" foes="00000000000100000110" cont="1"/>
        <request index="15" response="00000000000000000110" foes="00000000000000000110" cont="0"/>
        <request index="16" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="17" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="18" response="00000011100011001110" foes="00000011100011011110" cont="1"/>
        <request index="19" response="00000010000011000000" foes="00000010000011000000" cont="1"/>
    </junction>
    <junction id="E4" type="traffic_light" x="500.00" y="500.00" incLanes="top4E4_0 top4E4_1 right4E4_0 right4E4_1 E3E4_0 E3E4_1 D4E4_0 D4E4_1" intLanes=":E4_0_0 :E4_1_0 :E4_1_1 :E4_20_0 :E4_21_0 :E4_5_0 :E4_6_0 :E4_6_1 :E4_22_0 :E4_23_0 :E4_10_0 :E4_11_0 :E4_11_1 :E4_24_0 :E4_25_0 :E4_15_0 :E4_16_0 :E4_16_1 :E4_26_0 :E4_27_0" shape="493.60,510.40 506.40,510.40 506.84,508.18 507.40,507.40 508.18,506.84 509.18,506.51 510.40,506.40 510.40,493.60 508.18,493.16 507.40,492.60 506.84,491.82 506.51,490.82 506.40,489.60 493.60,489.60 493.16,491.82 492.60,492.60 491.82,493.16 490.82,493.49 489.60,493.60 489.60,506.40 491.82,506.84 492.60,507.40 493.16,508.18 493.49,509.18">
        <request index="0"  response="00000000000000000000" foes="00000000000011000000" cont="0"/>
        <request index="1"  response="01000000000000000000" foes="01111110000111000000" cont="0"/>
        <request index="2"  response="01000000000100000000" foes="01111110000111000000" cont="0"/>
        <request index="3"  response="01000001100100000000" foes="01110001101111000000" cont="1"/>
        <request index="4"  response="01000001100000000000" foes="01000001100000000000" cont="1"/>
        <request index="5"  response="00000001100000000000" foes="00000001100000000000" cont="0"/>
        <request index="6"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="7"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="8"  response="00110011100000001110" foes="00110111100000001110" cont="1"/>
        <request index="9"  response="00110000000000001000" foes="00110000000000001000" cont="1"/>
        <request index="10" response="00000000000000000000" foes="00110000000000000000" cont="0"/>
        <request index="11" response="00000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="12" response="01000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="13" response="01000000000100000110" foes="11110000000111000110" cont="1"/>
        <request index="14" response="00000000000100000110" foes="00000000000100000110" cont="1"/>
        <request index="15" response="00000000000000000110" foes="00000000000000000110" cont="0"/>
        <request index="16" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="17" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="18" response="00000011100011001110" foes="00000011100011011110" cont="1"/>
        <request index="19" response="00000010000011000000" foes="00000010000011000000" cont="1"/>
    </junction>
    <junction id="bottom0" type="priority" x="100.00" y="0.00" incLanes="A0bottom0_0 A0bottom0_1" intLanes=":bottom0_0_0" shape="100.00,0.00 93.60,0.00 100.00,0.00" fringe="outer">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="bottom1" type="priority" x="200.00" y="0.00" incLanes="B0bottom1_0 B0bottom1_1" intLanes=":bottom1_0_0" shape="200.00,0.00 193.60,0.00 200.00,0.00" fringe="outer">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="bottom2" type="priority" x="300.00" y="0.00" incLanes="C0bottom2_0 C0bottom2_1" intLanes=":bottom2_0_0" shape="300.00,0.00 293.60,0.00 300.00,0.00" fringe="outer">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="bottom3" type="priority" x="400.00" y="0.00" incLanes="D0bottom3_0 D0bottom3_1" intLanes=":bottom3_0_0" shape="400.00,0.00 393.60,0.00 400.00,0.00" fringe="outer">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="bottom4" type="priority" x="500.00" y="0.00" incLanes="E0bottom4_0 E0bottom4_1" intLanes=":bottom4_0_0" shape="500.00,0.00 493.60,0.00 500.00,0.00" fringe="outer">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="left0" type="priority" x="0.00" y="100.00" incLanes="A0left0_0 A0left0_1" intLanes=":left0_0_0" shape="0.00,100.00 0.00,106.40 0.00,100.00" fringe="outer">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="left1" type="priority" x="0.00" y="200.00" incLanes="A1left1_0 A1left1_1" intLanes=":left1_0_0" shape="0.00,200.00 0.00,206.40 0.00,200.00" fringe="outer">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="left2" type="priority" x="0.00" y="300.00" incLanes="A2left2_0 A2left2_1" intLanes=":left2_0_0" shape="0.00,300.00 0.00,306.40 0.00,300.00" fringe="outer">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="left3" type="priority" x="0.00" y="400.00" incLanes="A3left3_0 A3left3_1" intLanes=":left3_0_0" shape="0.00,400.00 0.00,406.40 0.00,400.00" fringe="outer">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="left4" type="priority" x="0.00" y="500.00" incLanes="A4left4_0 A4left4_1" intLanes=":left4_0_0" shape="0.00,500.00 0.00,506.40 0.00,500.00" fringe="outer">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="right0" type="priority" x="600.00" y="100.00" incLanes="E0right0_0 E0right0_1" intLanes=":right0_0_0" shape="600.00,100.00 600.00,93.60 600.00,100.00" fringe="outer">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="right1" type="priority" x="600.00" y="200.00" incLanes="E1right1_0 E1right1_1" intLanes=":right1_0_0" shape="600.00,200.00 600.00,193.60 600.00,200.00" fringe="outer">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="right2" type="priority" x="600.00" y="300.00" incLanes="E2right2_0 E2right2_1" intLanes=":right2_0_0" shape="600.00,300.00 600.00,293.60 600.00,300.00" fringe="outer">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="right3" type="priority" x="600.00" y="400.00" incLanes="E3right3_0 E3right3_1" intLanes=":right3_0_0" shape="600.00,400.00 600.00,393.60 600.00,400.00" fringe="outer">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="right4" type="priority" x="600.00" y="500.00" incLanes="E4right4_0 E4right4_1" intLanes=":right4_0_0" shape="600.00,500.00 600.00,493.60 600.00,500.00" fringe="outer">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="top0" type="priority" x="100.00" y="600.00" incLanes="A4top0_0 A4top0_1" intLanes=":top0_0_0" shape="100.00,600.00 106.40,600.00 100.00,600.00" fringe="outer">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="top1" type="priority" x="200.00" y="600.00" incLanes="B4top1_0 B4top1_1" intLanes=":top1_0_0" shape="200.00,600.00 206.40,600.00 200.00,600.00" fringe="outer">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="top2" type="priority" x="300.00" y="600.00" incLanes="C4top2_0 C4top2_1" intLanes=":top2_0_0" shape="300.00,600.00 306.40,600.00 300.00,600.00" fringe="outer">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="top3" type="priority" x="400.00" y="600.00" incLanes="D4top3_0 D4top3_1" intLanes=":top3_0_0" shape="400.00,600.00 406.40,600.00 400.00,600.00" fringe="outer">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="top4" type="priority" x="500.00" y="600.00" incLanes="E4top4_0 E4top4_1" intLanes=":top4_0_0" shape="500.00,600.00 506.40,600.00 500.00,600.00" fringe="outer">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>

    <junction id=":A0_20_0" type="internal" x="99.11" y="105.44" incLanes=":A0_3_0 bottom0A0_0 bottom0A0_1" intLanes=":A0_6_0 :A0_6_1 :A0_8_0 :A0_9_0 :A0_10_0 :A0_11_0 :A0_11_1 :A0_16_0 :A0_16_1 :A0_18_0"/>
    <junction id=":A0_21_0" type="internal" x="99.20" y="109.20" incLanes=":A0_4_0 B0A0_0 bottom0A0_0 bottom0A0_1 left0A0_1" intLanes=":A0_5_0 :A0_11_0 :A0_11_1 :A0_18_0"/>
    <junction id=":A0_22_0" type="internal" x="105.44" y="100.89" incLanes=":A0_8_0 left0A0_0 left0A0_1" intLanes=":A0_1_0 :A0_1_1 :A0_3_0 :A0_11_0 :A0_11_1 :A0_13_0 :A0_14_0 :A0_15_0 :A0_16_0 :A0_16_1"/>
    <junction id=":A0_23_0" type="internal" x="109.20" y="100.80" incLanes=":A0_9_0 A1A0_1 bottom0A0_0 left0A0_0 left0A0_1" intLanes=":A0_3_0 :A0_10_0 :A0_16_0 :A0_16_1"/>
    <junction id=":A0_24_0" type="internal" x="100.89" y="94.56" incLanes=":A0_13_0 A1A0_0 A1A0_1" intLanes=":A0_0_0 :A0_1_0 :A0_1_1 :A0_6_0 :A0_6_1 :A0_8_0 :A0_16_0 :A0_16_1 :A0_18_0 :A0_19_0"/>
    <junction id=":A0_25_0" type="internal" x="100.80" y="90.80" incLanes=":A0_14_0 A1A0_0 A1A0_1 B0A0_1 left0A0_0" intLanes=":A0_1_0 :A0_1_1 :A0_8_0 :A0_15_0"/>
    <junction id=":A0_26_0" type="internal" x="94.56" y="99.11" incLanes=":A0_18_0 B0A0_0 B0A0_1" intLanes=":A0_1_0 :A0_1_1 :A0_3_0 :A0_4_0 :A0_5_0 :A0_6_0 :A0_6_1 :A0_11_0 :A0_11_1 :A0_13_0"/>
    <junction id=":A0_27_0" type="internal" x="90.80" y="99.20" incLanes=":A0_19_0 A1A0_0 B0A0_0 B0A0_1 bottom0A0_1" intLanes=":A0_0_0 :A0_6_0 :A0_6_1 :A0_13_0"/>
    <junction id=":A1_20_0" type="internal" x="99.11" y="205.44" incLanes=":A1_3_0 A0A1_0 A0A1_1" intLanes=":A1_6_0 :A1_6_1 :A1_8_0 :A1_9_0 :A1_10_0 :A1_11_0 :A1_11_1 :A1_16_0 :A1_16_1 :A1_18_0"/>
    <junction id=":A1_21_0" type="internal" x="99.20" y="209.20" incLanes=":A1_4_0 A0A1_0 A0A1_1 B1A1_0 left1A1_1" intLanes=":A1_5_0 :A1_11_0 :A1_11_1 :A1_18_0"/>
    <junction id=":A1_22_0" type="internal" x="105.44" y="200.89" incLanes=":A1_8_0 left1A1_0 left1A1_1" intLanes=":A1_1_0 :A1_1_1 :A1_3_0 :A1_11_0 :A1_11_1 :A1_13_0 :A1_14_0 :A1_15_0 :A1_16_0 :A1_16_1"/>
    <junction id=":A1_23_0" type="internal" x="109.20" y="200.80" incLanes=":A1_9_0 A0A1_0 A2A1_1 left1A1_0 left1A1_1" intLanes=":A1_3_0 :A1_10_0 :A1_16_0 :A1_16_1"/>
    <junction id=":A1_24_0" type="internal" x="100.89" y="194.56" incLanes=":A1_13_0 A2A1_0 A2A1_1" intLanes=":A1_0_0 :A1_1_0 :A1_1_1 :A1_6_0 :A1_6_1 :A1_8_0 :A1_16_0 :A1_16_1 :A1_18_0 :A1_19_0"/>
    <junction id=":A1_25_0" type="internal" x="100.80" y="190.80" incLanes=":A1_14_0 A2A1_0 A2A1_1 B1A1_1 left1A1_0" intLanes=":A1_1_0 :A1_1_1 :A1_8_0 :A1_15_0"/>
    <junction id=":A1_26_0" type="internal" x="94.56" y="199.11" incLanes=":A1_18_0 B1A1_0 B1A1_1" intLanes=":A1_1_0 :A1_1_1 :A1_3_0 :A1_4_0 :A1_5_0 :A1_6_0 :A1_6_1 :A1_11_0 :A1_11_1 :A1_13_0"/>
    <junction id=":A1_27_0" type="internal" x="90.80" y="199.20" incLanes=":A1_19_0 A0A1_1 A2A1_0 B1A1_0 B1A1_1" intLanes=":A1_0_0 :A1_6_0 :A1_6_1 :A1_13_0"/>
    <junction id=":A2_20_0" type="internal" x="99.11" y="305.44" incLanes=":A2_3_0 A1A2_0 A1A2_1" intLanes=":A2_6_0 :A2_6_1 :A2_8_0 :A2_9_0 :A2_10_0 :A2_11_0 :A2_11_1 :A2_16_0 :A2_16_1 :A2_18_0"/>
    <junction id=":A2_21_0" type="internal" x="99.20" y="309.20" incLanes=":A2_4_0 A1A2_0 A1A2_1 B2A2_0 left2A2_1" intLanes=":A2_5_0 :A2_11_0 :A2_11_1 :A2_18_0"/>
    <junction id=":A2_22_0" type="internal" x="105.44" y="300.89" incLanes=":A2_8_0 left2A2_0 left2A2_1" intLanes=":A2_1_0 :A2_1_1 :A2_3_0 :A2_11_0 :A2_11_1 :A2_13_0 :A2_14_0 :A2_15_0 :A2_16_0 :A2_16_1"/>
    <junction id=":A2_23_0" type="internal" x="109.20" y="300.80" incLanes=":A2_9_0 A1A2_0 A3A2_1 left2A2_0 left2A2_1" intLanes=":A2_3_0 :A2_10_0 :A2_16_0 :A2_16_1"/>
    <junction id=":A2_24_0" type="internal" x="100.89" y="294.56" incLanes=":A2_13_0 A3A2_0 A3A2_1" intLanes=":A2_0_0 :A2_1_0 :A2_1_1 :A2_6_0 :A2_6_1 :A2_8_0 :A2_16_0 :A2_16_1 :A2_18_0 :A2_19_0"/>
    <junction id=":A2_25_0" type="internal" x="100.80" y="290.80" incLanes=":A2_14_0 A3A2_0 A3A2_1 B2A2_1 left2A2_0" intLanes=":A2_1_0 :A2_1_1 :A2_8_0 :A2_15_0"/>
    <junction id=":A2_26_0" type="internal" x="94.56" y="299.11" incLanes=":A2_18_0 B2A2_0 B2A2_1" intLanes=":A2_1_0 :A2_1_1 :A2_3_0 :A2_4_0 :A2_5_0 :A2_6_0 :A2_6_1 :A2_11_0 :A2_11_1 :A2_13_0"/>
    <junction id=":A2_27_0" type="internal" x="90.80" y="299.20" incLanes=":A2_19_0 A1A2_1 A3A2_0 B2A2_0 B2A2_1" intLanes=":A2_0_0 :A2_6_0 :A2_6_1 :A2_13_0"/>
    <junction id=":A3_20_0" type="internal" x="99.11" y="405.44" incLanes=":A3_3_0 A2A3_0 A2A3_1" intLanes=":A3_6_0 :A3_6_1 :A3_8_0 :A3_9_0 :A3_10_0 :A3_11_0 :A3_11_1 :A3_16_0 :A3_16_1 :A3_18_0"/>
    <junction id=":A3_21_0" type="internal" x="99.20" y="409.20" incLanes=":A3_4_0 A2A3_0 A2A3_1 B3A3_0 left3A3_1" intLanes=":A3_5_0 :A3_11_0 :A3_11_1 :A3_18_0"/>
    <junction id=":A3_22_0" type="internal" x="105.44" y="400.89" incLanes=":A3_8_0 left3A3_0 left3A3_1" intLanes=":A3_1_0 :A3_1_1 :A3_3_0 :A3_11_0 :A3_11_1 :A3_13_0 :A3_14_0 :A3_15_0 :A3_16_0 :A3_16_1"/>
    <junction id=":A3_23_0" type="internal" x="109.20" y="400.80" incLanes=":A3_9_0 A2A3_0 A4A3_1 left3A3_0 left3A3_1" intLanes=":A3_3_0 :A3_10_0 :A3_16_0 :A3_16_1"/>
    <junction id=":A3_24_0" type="internal" x="100.89" y="394.56" incLanes=":A3_13_0 A4A3_0 A4A3_1" intLanes=":A3_0_0 :A3_1_0 :A3_1_1 :A3_6_0 :A3_6_1 :A3_8_0 :A3_16_0 :A3_16_1 :A3_18_0 :A3_19_0"/>
    <junction id=":A3_25_0" type="internal" x="100.80" y="390.80" incLanes=":A3_14_0 A4A3_0 A4A3_1 B3A3_1 left3A3_0" intLanes=":A3_1_0 :A3_1_1 :A3_8_0 :A3_15_0"/>
    <junction id=":A3_26_0" type="internal" x="94.56" y="399.11" incLanes=":A3_18_0 B3A3_0 B3A3_1" intLanes=":A3_1_0 :A3_1_1 :A3_3_0 :A3_4_0 :A3_5_0 :A3_6_0 :A3_6_1 :A3_11_0 :A3_11_1 :A3_13_0"/>
    <junction id=":A3_27_0" type="internal" x="90.80" y="399.20" incLanes=":A3_19_0 A2A3_1 A4A3_0 B3A3_0 B3A3_1" intLanes=":A3_0_0 :A3_6_0 :A3_6_1 :A3_13_0"/>
    <junction id=":A4_20_0" type="internal" x="99.11" y="505.44" incLanes=":A4_3_0 A3A4_0 A3A4_1" intLanes=":A4_6_0 :A4_6_1 :A4_8_0 :A4_9_0 :A4_10_0 :A4_11_0 :A4_11_1 :A4_16_0 :A4_16_1 :A4_18_0"/>
    <junction id=":A4_21_0" type="internal" x="99.20" y="509.20" incLanes=":A4_4_0 A3A4_0 A3A4_1 B4A4_0 left4A4_1" intLanes=":A4_5_0 :A4_11_0 :A4_11_1 :A4_18_0"/>
    <junction id=":A4_22_0" type="internal" x="105.44" y="500.89" incLanes=":A4_8_0 left4A4_0 left4A4_1" intLanes=":A4_1_0 :A4_1_1 :A4_3_0 :A4_11_0 :A4_11_1 :A4_13_0 :A4_14_0 :A4_15_0 :A4_16_0 :A4_16_1"/>
    <junction id=":A4_23_0" type="internal" x="109.20" y="500.80" incLanes=":A4_9_0 A3A4_0 left4A4_0 left4A4_1 top0A4_1" intLanes=":A4_3_0 :A4_10_0 :A4_16_0 :A4_16_1"/>
    <junction id=":A4_24_0" type="internal" x="100.89" y="494.56" incLanes=":A4_13_0 top0A4_0 top0A4_1" intLanes=":A4_0_0 :A4_1_0 :A4_1_1 :A4_6_0 :A4_6_1 :A4_8_0 :A4_16_0 :A4_16_1 :A4_18_0 :A4_19_0"/>
    <junction id=":A4_25_0" type="internal" x="100.80" y="490.80" incLanes=":A4_14_0 B4A4_1 left4A4_0 top0A4_0 top0A4_1" intLanes=":A4_1_0 :A4_1_1 :A4_8_0 :A4_15_0"/>
    <junction id=":A4_26_0" type="internal" x="94.56" y="499.11" incLanes=":A4_18_0 B4A4_0 B4A4_1" intLanes=":A4_1_0 :A4_1_1 :A4_3_0 :A4_4_0 :A4_5_0 :A4_6_0 :A4_6_1 :A4_11_0 :A4_11_1 :A4_13_0"/>
    <junction id=":A4_27_0" type="internal" x="90.80" y="499.20" incLanes=":A4_19_0 A3A4_1 B4A4_0 B4A4_1 top0A4_0" intLanes=":A4_0_0 :A4_6_0 :A4_6_1 :A4_13_0"/>
    <junction id=":B0_20_0" type="internal" x="199.11" y="105.44" incLanes=":B0_3_0 bottom1B0_0 bottom1B0_1" intLanes=":B0_6_0 :B0_6_1 :B0_8_0 :B0_9_0 :B0_10_0 :B0_11_0 :B0_11_1 :B0_16_0 :B0_16_1 :B0_18_0"/>
    <junction id=":B0_21_0" type="internal" x="199.20" y="109.20" incLanes=":B0_4_0 A0B0_1 C0B0_0 bottom1B0_0 bottom1B0_1" intLanes=":B0_5_0 :B0_11_0 :B0_11_1 :B0_18_0"/>
    <junction id=":B0_22_0" type="internal" x="205.44" y="100.89" incLanes=":B0_8_0 A0B0_0 A0B0_1" intLanes=":B0_1_0 :B0_1_1 :B0_3_0 :B0_11_0 :B0_11_1 :B0_13_0 :B0_14_0 :B0_15_0 :B0_16_0 :B0_16_1"/>
    <junction id=":B0_23_0" type="internal" x="209.20" y="100.80" incLanes=":B0_9_0 A0B0_0 A0B0_1 B1B0_1 bottom1B0_0" intLanes=":B0_3_0 :B0_10_0 :B0_16_0 :B0_16_1"/>
    <junction id=":B0_24_0" type="internal" x="200.89" y="94.56" incLanes=":B0_13_0 B1B0_0 B1B0_1" intLanes=":B0_0_0 :B0_1_0 :B0_1_1 :B0_6_0 :B0_6_1 :B0_8_0 :B0_16_0 :B0_16_1 :B0_18_0 :B0_19_0"/>
    <junction id=":B0_25_0" type="internal" x="200.80" y="90.80" incLanes=":B0_14_0 A0B0_0 B1B0_0 B1B0_1 C0B0_1" intLanes=":B0_1_0 :B0_1_1 :B0_8_0 :B0_15_0"/>
    <junction id=":B0_26_0" type="internal" x="194.56" y="99.11" incLanes=":B0_18_0 C0B0_0 C0B0_1" intLanes=":B0_1_0 :B0_1_1 :B0_3_0 :B0_4_0 :B0_5_0 :B0_6_0 :B0_6_1 :B0_11_0 :B0_11_1 :B0_13_0"/>
    <junction id=":B0_27_0" type="internal" x="190.80" y="99.20" incLanes=":B0_19_0 B1B0_0 C0B0_0 C0B0_1 bottom1B0_1" intLanes=":B0_0_0 :B0_6_0 :B0_6_1 :B0_13_0"/>
    <junction id=":B1_20_0" type="internal" x="199.11" y="205.44" incLanes=":B1_3_0 B0B1_0 B0B1_1" intLanes=":B1_6_0 :B1_6_1 :B1_8_0 :B1_9_0 :B1_10_0 :B1_11_0 :B1_11_1 :B1_16_0 :B1_16_1 :B1_18_0"/>
    <junction id=":B1_21_0" type="internal" x="199.20" y="209.20" incLanes=":B1_4_0 A1B1_1 B0B1_0 B0B1_1 C1B1_0" intLanes=":B1_5_0 :B1_11_0 :B1_11_1 :B1_18_0"/>
    <junction id=":B1_22_0" type="internal" x="205.44" y="200.89" incLanes=":B1_8_0 A1B1_0 A1B1_1" intLanes=":B1_1_0 :B1_1_1 :B1_3_0 :B1_11_0 :B1_11_1 :B1_13_0 :B1_14_0 :B1_15_0 :B1_16_0 :B1_16_1"/>
    <junction id=":B1_23_0" type="internal" x="209.20" y="200.80" incLanes=":B1_9_0 A1B1_0 A1B1_1 B0B1_0 B2B1_1" intLanes=":B1_3_0 :B1_10_0 :B1_16_0 :B1_16_1"/>
    <junction id=":B1_24_0" type="internal" x="200.89" y="194.56" incLanes=":B1_13_0 B2B1_0 B2B1_1" intLanes=":B1_0_0 :B1_1_0 :B1_1_1 :B1_6_0 :B1_6_1 :B1_8_0 :B1_16_0 :B1_16_1 :B1_18_0 :B1_19_0"/>
    <junction id=":B1_25_0" type="internal" x="200.80" y="190.80" incLanes=":B1_14_0 A1B1_0 B2B1_0 B2B1_1 C1B1_1" intLanes=":B1_1_0 :B1_1_1 :B1_8_0 :B1_15_0"/>
    <junction id=":B1_26_0" type="internal" x="194.56" y="199.11" incLanes=":B1_18_0 C1B1_0 C1B1_1" intLanes=":B1_1_0 :B1_1_1 :B1_3_0 :B1_4_0 :B1_5_0 :B1_6_0 :B1_6_1 :B1_11_0 :B1_11_1 :B1_13_0"/>
    <junction id=":B1_27_0" type="internal" x="190.80" y="199.20" incLanes=":B1_19_0 B0B1_1 B2B1_0 C1B1_0 C1B1_1" intLanes=":B1_0_0 :B1_6_0 :B1_6_1 :B1_13_0"/>
    <junction id=":B2_20_0" type="internal" x="199.11" y="305.44" incLanes=":B2_3_0 B1B2_0 B1B2_1" intLanes=":B2_6_0 :B2_6_1 :B2_8_0 :B2_9_0 :B2_10_0 :B2_11_0 :B2_11_1 :B2_16_0 :B2_16_1 :B2_18_0"/>
    <junction id=":B2_21_0" type="internal" x="199.20" y="309.20" incLanes=":B2_4_0 A2B2_1 B1B2_0 B1B2_1 C2B2_0" intLanes=":B2_5_0 :B2_11_0 :B2_11_1 :B2_18_0"/>
    <junction id=":B2_22_0" type="internal" x="205.44" y="300.89" incLanes=":B2_8_0 A2B2_0 A2B2_1" intLanes=":B2_1_0 :B2_1_1 :B2_3_0 :B2_11_0 :B2_11_1 :B2_13_0 :B2_14_0 :B2_15_0 :B2_16_0 :B2_16_1"/>
    <junction id=":B2_23_0" type="internal" x="209.20" y="300.80" incLanes=":B2_9_0 A2B2_0 A2B2_1 B1B2_0 B3B2_1" intLanes=":B2_3_0 :B2_10_0 :B2_16_0 :B2_16_1"/>
    <junction id=":B2_24_0" type="internal" x="200.89" y="294.56" incLanes=":B2_13_0 B3B2_0 B3B2_1" intLanes=":B2_0_0 :B2_1_0 :B2_1_1 :B2_6_0 :B2_6_1 :B2_8_0 :B2_16_0 :B2_16_1 :B2_18_0 :B2_19_0"/>
    <junction id=":B2_25_0" type="internal" x="200.80" y="290.80" incLanes=":B2_14_0 A2B2_0 B3B2_0 B3B2_1 C2B2_1" intLanes=":B2_1_0 :B2_1_1 :B2_8_0 :B2_15_0"/>
    <junction id=":B2_26_0" type="internal" x="194.56" y="299.11" incLanes=":B2_18_0 C2B2_0 C2B2_1" intLanes=":B2_1_0 :B2_1_1 :B2_3_0 :B2_4_0 :B2_5_0 :B2_6_0 :B2_6_1 :B2_11_0 :B2_11_1 :B2_13_0"/>
    <junction id=":B2_27_0" type="internal" x="190.80" y="299.20" incLanes=":B2_19_0 B1B2_1 B3B2_0 C2B2_0 C2B2_1" intLanes=":B2_0_0 :B2_6_0 :B2_6_1 :B2_13_0"/>
    <junction id=":B3_20_0" type="internal" x="199.11" y="405.44" incLanes=":B3_3_0 B2B3_0 B2B3_1" intLanes=":B3_6_0 :B3_6_1 :B3_8_0 :B3_9_0 :B3_10_0 :B3_11_0 :B3_11_1 :B3_16_0 :B3_16_1 :B3_18_0"/>
    <junction id=":B3_21_0" type="internal" x="199.20" y="409.20" incLanes=":B3_4_0 A3B3_1 B2B3_0 B2B3_1 C3B3_0" intLanes=":B3_5_0 :B3_11_0 :B3_11_1 :B3_18_0"/>
    <junction id=":B3_22_0" type="internal" x="205.44" y="400.89" incLanes=":B3_8_0 A3B3_0 A3B3_1" intLanes=":B3_1_0 :B3_1_1 :B3_3_0 :B3_11_0 :B3_11_1 :B3_13_0 :B3_14_0 :B3_15_0 :B3_16_0 :B3_16_1"/>
    <junction id=":B3_23_0" type="internal" x="209.20" y="400.80" incLanes=":B3_9_0 A3B3_0 A3B3_1 B2B3_0 B4B3_1" intLanes=":B3_3_0 :B3_10_0 :B3_16_0 :B3_16_1"/>
    <junction id=":B3_24_0" type="internal" x="200.89" y="394.56" incLanes=":B3_13_0 B4B3_0 B4B3_1" intLanes=":B3_0_0 :B3_1_0 :B3_1_1 :B3_6_0 :B3_6_1 :B3_8_0 :B3_16_0 :B3_16_1 :B3_18_0 :B3_19_0"/>
    <junction id=":B3_25_0" type="internal" x="200.80" y="390.80" incLanes=":B3_14_0 A3B3_0 B4B3_0 B4B3_1 C3B3_1" intLanes=":B3_1_0 :B3_1_1 :B3_8_0 :B3_15_0"/>
    <junction id=":B3_26_0" type="internal" x="194.56" y="399.11" incLanes=":B3_18_0 C3B3_0 C3B3_1" intLanes=":B3_1_0 :B3_1_1 :B3_3_0 :B3_4_0 :B3_5_0 :B3_6_0 :B3_6_1 :B3_11_0 :B3_11_1 :B3_13_0"/>
    <junction id=":B3_27_0" type="internal" x="190.80" y="399.20" incLanes=":B3_19_0 B2B3_1 B4B3_0 C3B3_0 C3B3_1" intLanes=":B3_0_0 :B3_6_0 :B3_6_1 :B3_13_0"/>
    <junction id=":B4_20_0" type="internal" x="199.11" y="505.44" incLanes=":B4_3_0 B3B4_0 B3B4_1" intLanes=":B4_6_0 :B4_6_1 :B4_8_0 :B4_9_0 :B4_10_0 :B4_11_0 :B4_11_1 :B4_16_0 :B4_16_1 :B4_18_0"/>
    <junction id=":B4_21_0" type="internal" x="199.20" y="509.20" incLanes=":B4_4_0 A4B4_1 B3B4_0 B3B4_1 C4B4_0" intLanes=":B4_5_0 :B4_11_0 :B4_11_1 :B4_18_0"/>
    <junction id=":B4_22_0" type="internal" x="205.44" y="500.89" incLanes=":B4_8_0 A4B4_0 A4B4_1" intLanes=":B4_1_0 :B4_1_1 :B4_3_0 :B4_11_0 :B4_11_1 :B4_13_0 :B4_14_0 :B4_15_0 :B4_16_0 :B4_16_1"/>
    <junction id=":B4_23_0" type="internal" x="209.20" y="500.80" incLanes=":B4_9_0 A4B4_0 A4B4_1 B3B4_0 top1B4_1" intLanes=":B4_3_0 :B4_10_0 :B4_16_0 :B4_16_1"/>
    <junction id=":B4_24_0" type="internal" x="200.89" y="494.56" incLanes=":B4_13_0 top1B4_0 top1B4_1" intLanes=":B4_0_0 :B4_1_0 :B4_1_1 :B4_6_0 :B4_6_1 :B4_8_0 :B4_16_0 :B4_16_1 :B4_18_0 :B4_19_0"/>
    <junction id=":B4_25_0" type="internal" x="200.80" y="490.80" incLanes=":B4_14_0 A4B4_0 C4B4_1 top1B4_0 top1B4_1" intLanes=":B4_1_0 :B4_1_1 :B4_8_0 :B4_15_0"/>
    <junction id=":B4_26_0" type="internal" x="194.56" y="499.11" incLanes=":B4_18_0 C4B4_0 C4B4_1" intLanes=":B4_1_0 :B4_1_1 :B4_3_0 :B4_4_0 :B4_5_0 :B4_6_0 :B4_6_1 :B4_11_0 :B4_11_1 :B4_13_0"/>
    <junction id=":B4_27_0" type="internal" x="190.80" y="499.20" incLanes=":B4_19_0 B3B4_1 C4B4_0 C4B4_1 top1B4_0" intLanes=":B4_0_0 :B4_6_0 :B4_6_1 :B4_13_0"/>
    <junction id=":C0_20_0" type="internal" x="299.11" y="105.44" incLanes=":C0_3_0 bottom2C0_0 bottom2C0_1" intLanes=":C0_6_0 :C0_6_1 :C0_8_0 :C0_9_0 :C0_10_0 :C0_11_0 :C0_11_1 :C0_16_0 :C0_16_1 :C0_18_0"/>
    <junction id=":C0_21_0" type="internal" x="299.20" y="109.20" incLanes=":C0_4_0 B0C0_1 D0C0_0 bottom2C0_0 bottom2C0_1" intLanes=":C0_5_0 :C0_11_0 :C0_11_1 :C0_18_0"/>
    <junction id=":C0_22_0" type="internal" x="305.44" y="100.89" incLanes=":C0_8_0 B0C0_0 B0C0_1" intLanes=":C0_1_0 :C0_1_1 :C0_3_0 :C0_11_0 :C0_11_1 :C0_13_0 :C0_14_0 :C0_15_0 :C0_16_0 :C0_16_1"/>
    <junction id=":C0_23_0" type="internal" x="309.20" y="100.80" incLanes=":C0_9_0 B0C0_0 B0C0_1 C1C0_1 bottom2C0_0" intLanes=":C0_3_0 :C0_10_0 :C0_16_0 :C0_16_1"/>
    <junction id=":C0_24_0" type="internal" x="300.89" y="94.56" incLanes=":C0_13_0 C1C0_0 C1C0_1" intLanes=":C0_0_0 :C0_1_0 :C0_1_1 :C0_6_0 :C0_6_1 :C0_8_0 :C0_16_0 :C0_16_1 :C0_18_0 :C0_19_0"/>
    <junction id=":C0_25_0" type="internal" x="300.80" y="90.80" incLanes=":C0_14_0 B0C0_0 C1C0_0 C1C0_1 D0C0_1" intLanes=":C0_1_0 :C0_1_1 :C0_8_0 :C0_15_0"/>
    <junction id=":C0_26_0" type="internal" x="294.56" y="99.11" incLanes=":C0_18_0 D0C0_0 D0C0_1" intLanes=":C0_1_0 :C0_1_1 :C0_3_0 :C0_4_0 :C0_5_0 :C0_6_0 :C0_6_1 :C0_11_0 :C0_11_1 :C0_13_0"/>
    <junction id=":C0_27_0" type="internal" x="290.80" y="99.20" incLanes=":C0_19_0 C1C0_0 D0C0_0 D0C0_1 bottom2C0_1" intLanes=":C0_0_0 :C0_6_0 :C0_6_1 :C0_13_0"/>
    <junction id=":C1_20_0" type="internal" x="299.11" y="205.44" incLanes=":C1_3_0 C0C1_0 C0C1_1" intLanes=":C1_6_0 :C1_6_1 :C1_8_0 :C1_9_0 :C1_10_0 :C1_11_0 :C1_11_1 :C1_16_0 :C1_16_1 :C1_18_0"/>
    <junction id=":C1_21_0" type="internal" x="299.20" y="209.20" incLanes=":C1_4_0 B1C1_1 C0C1_0 C0C1_1 D1C1_0" intLanes=":C1_5_0 :C1_11_0 :C1_11_1 :C1_18_0"/>
    <junction id=":C1_22_0" type="internal" x="305.44" y="200.89" incLanes=":C1_8_0 B1C1_0 B1C1_1" intLanes=":C1_1_0 :C1_1_1 :C1_3_0 :C1_11_0 :C1_11_1 :C1_13_0 :C1_14_0 :C1_15_0 :C1_16_0 :C1_16_1"/>
    <junction id=":C1_23_0" type="internal" x="309.20" y="200.80" incLanes=":C1_9_0 B1C1_0 B1C1_1 C0C1_0 C2C1_1" intLanes=":C1_3_0 :C1_10_0 :C1_16_0 :C1_16_1"/>
    <junction id=":C1_24_0" type="internal" x="300.89" y="194.56" incLanes=":C1_13_0 C2C1_0 C2C1_1" intLanes=":C1_0_0 :C1_1_0 :C1_1_1 :C1_6_0 :C1_6_1 :C1_8_0 :C1_16_0 :C1_16_1 :C1_18_0 :C1_19_0"/>
    <junction id=":C1_25_0" type="internal" x="300.80" y="190.80" incLanes=":C1_14_0 B1C1_0 C2C1_0 C2C1_1 D1C1_1" intLanes=":C1_1_0 :C1_1_1 :C1_8_0 :C1_15_0"/>
    <junction id=":C1_26_0" type="internal" x="294.56" y="199.11" incLanes=":C1_18_0 D1C1_0 D1C1_1" intLanes=":C1_1_0 :C1_1_1 :C1_3_0 :C1_4_0 :C1_5_0 :C1_6_0 :C1_6_1 :C1_11_0 :C1_11_1 :C1_13_0"/>
    <junction id=":C1_27_0" type="internal" x="290.80" y="199.20" incLanes=":C1_19_0 C0C1_1 C2C1_0 D1C1_0 D1C1_1" intLanes=":C1_0_0 :C1_6_0 :C1_6_1 :C1_13_0"/>
    <junction id=":C2_20_0" type="internal" x="299.11" y="305.44" incLanes=":C2_3_0 C1C2_0 C1C2_1" intLanes=":C2_6_0 :C2_6_1 :C2_8_0 :C2_9_0 :C2_10_0 :C2_11_0 :C2_11_1 :C2_16_0 :C2_16_1 :C2_18_0"/>
    <junction id=":C2_21_0" type="internal" x="299.20" y="309.20" incLanes=":C2_4_0 B2C2_1 C1C2_0 C1C2_1 D2C2_0" intLanes=":C2_5_0 :C2_11_0 :C2_11_1 :C2_18_0"/>
    <junction id=":C2_22_0" type="internal" x="305.44" y="300.89" incLanes=":C2_8_0 B2C2_0 B2C2_1" intLanes=":C2_1_0 :C2_1_1 :C2_3_0 :C2_11_0 :C2_11_1 :C2_13_0 :C2_14_0 :C2_15_0 :C2_16_0 :C2_16_1"/>
    <junction id=":C2_23_0" type="internal" x="309.20" y="300.80" incLanes=":C2_9_0 B2C2_0 B2C2_1 C1C2_0 C3C2_1" intLanes=":C2_3_0 :C2_10_0 :C2_16_0 :C2_16_1"/>
    <junction id=":C2_24_0" type="internal" x="300.89" y="294.56" incLanes=":C2_13_0 C3C2_0 C3C2_1" intLanes=":C2_0_0 :C2_1_0 :C2_1_1 :C2_6_0 :C2_6_1 :C2_8_0 :C2_16_0 :C2_16_1 :C2_18_0 :C2_19_0"/>
    <junction id=":C2_25_0" type="internal" x="300.80" y="290.80" incLanes=":C2_14_0 B2C2_0 C3C2_0 C3C2_1 D2C2_1" intLanes=":C2_1_0 :C2_1_1 :C2_8_0 :C2_15_0"/>
    <junction id=":C2_26_0" type="internal" x="294.56" y="299.11" incLanes=":C2_18_0 D2C2_0 D2C2_1" intLanes=":C2_1_0 :C2_1_1 :C2_3_0 :C2_4_0 :C2_5_0 :C2_6_0 :C2_6_1 :C2_11_0 :C2_11_1 :C2_13_0"/>
    <junction id=":C2_27_0" type="internal" x="290.80" y="299.20" incLanes=":C2_19_0 C1C2_1 C3C2_0 D2C2_0 D2C2_1" intLanes=":C2_0_0 :C2_6_0 :C2_6_1 :C2_13_0"/>
    <junction id=":C3_20_0" type="internal" x="299.11" y="405.44" incLanes=":C3_3_0 C2C3_0 C2C3_1" intLanes=":C3_6_0 :C3_6_1 :C3_8_0 :C3_9_0 :C3_10_0 :C3_11_0 :C3_11_1 :C3_16_0 :C3_16_1 :C3_18_0"/>
    <junction id=":C3_21_0" type="internal" x="299.20" y="409.20" incLanes=":C3_4_0 B3C3_1 C2C3_0 C2C3_1 D3C3_0" intLanes=":C3_5_0 :C3_11_0 :C3_11_1 :C3_18_0"/>
    <junction id=":C3_22_0" type="internal" x="305.44" y="400.89" incLanes=":C3_8_0 B3C3_0 B3C3_1" intLanes=":C3_1_0 :C3_1_1 :C3_3_0 :C3_11_0 :C3_11_1 :C3_13_0 :C3_14_0 :C3_15_0 :C3_16_0 :C3_16_1"/>
    <junction id=":C3_23_0" type="internal" x="309.20" y="400.80" incLanes=":C3_9_0 B3C3_0 B3C3_1 C2C3_0 C4C3_1" intLanes=":C3_3_0 :C3_10_0 :C3_16_0 :C3_16_1"/>
    <junction id=":C3_24_0" type="internal" x="300.89" y="394.56" incLanes=":C3_13_0 C4C3_0 C4C3_1" intLanes=":C3_0_0 :C3_1_0 :C3_1_1 :C3_6_0 :C3_6_1 :C3_8_0 :C3_16_0 :C3_16_1 :C3_18_0 :C3_19_0"/>
    <junction id=":C3_25_0" type="internal" x="300.80" y="390.80" incLanes=":C3_14_0 B3C3_0 C4C3_0 C4C3_1 D3C3_1" intLanes=":C3_1_0 :C3_1_1 :C3_8_0 :C3_15_0"/>
    <junction id=":C3_26_0" type="internal" x="294.56" y="399.11" incLanes=":C3_18_0 D3C3_0 D3C3_1" intLanes=":C3_1_0 :C3_1_1 :C3_3_0 :C3_4_0 :C3_5_0 :C3_6_0 :C3_6_1 :C3_11_0 :C3_11_1 :C3_13_0"/>
    <junction id=":C3_27_0" type="internal" x="290.80" y="399.20" incLanes=":C3_19_0 C2C3_1 C4C3_0 D3C3_0 D3C3_1" intLanes=":C3_0_0 :C3_6_0 :C3_6_1 :C3_13_0"/>
    <junction id=":C4_20_0" type="internal" x="299.11" y="505.44" incLanes=":C4_3_0 C3C4_0 C3C4_1" intLanes=":C4_6_0 :C4_6_1 :C4_8_0 :C4_9_0 :C4_10_0 :C4_11_0 :C4_11_1 :C4_16_0 :C4_16_1 :C4_18_0"/>
    <junction id=":C4_21_0" type="internal" x="299.20" y="509.20" incLanes=":C4_4_0 B4C4_1 C3C4_0 C3C4_1 D4C4_0" intLanes=":C4_5_0 :C4_11_0 :C4_11_1 :C4_18_0"/>
    <junction id=":C4_22_0" type="internal" x="305.44" y="500.89" incLanes=":C4_8_0 B4C4_0 B4C4_1" intLanes=":C4_1_0 :C4_1_1 :C4_3_0 :C4_11_0 :C4_11_1 :C4_13_0 :C4_14_0 :C4_15_0 :C4_16_0 :C4_16_1"/>
    <junction id=":C4_23_0" type="internal" x="309.20" y="500.80" incLanes=":C4_9_0 B4C4_0 B4C4_1 C3C4_0 top2C4_1" intLanes=":C4_3_0 :C4_10_0 :C4_16_0 :C4_16_1"/>
    <junction id=":C4_24_0" type="internal" x="300.89" y="494.56" incLanes=":C4_13_0 top2C4_0 top2C4_1" intLanes=":C4_0_0 :C4_1_0 :C4_1_1 :C4_6_0 :C4_6_1 :C4_8_0 :C4_16_0 :C4_16_1 :C4_18_0 :C4_19_0"/>
    <junction id=":C4_25_0" type="internal" x="300.80" y="490.80" incLanes=":C4_14_0 B4C4_0 D4C4_1 top2C4_0 top2C4_1" intLanes=":C4_1_0 :C4_1_1 :C4_8_0 :C4_15_0"/>
    <junction id=":C4_26_0" type="internal" x="294.56" y="499.11" incLanes=":C4_18_0 D4C4_0 D4C4_1" intLanes=":C4_1_0 :C4_1_1 :C4_3_0 :C4_4_0 :C4_5_0 :C4_6_0 :C4_6_1 :C4_11_0 :C4_11_1 :C4_13_0"/>
    <junction id=":C4_27_0" type="internal" x="290.80" y="499.20" incLanes=":C4_19_0 C3C4_1 D4C4_0 D4C4_1 top2C4_0" intLanes=":C4_0_0 :C4_6_0 :C4_6_1 :C4_13_0"/>
    <junction id=":D0_20_0" type="internal" x="399.11" y="105.44" incLanes=":D0_3_0 bottom3D0_0 bottom3D0_1" intLanes=":D0_6_0 :D0_6_1 :D0_8_0 :D0_9_0 :D0_10_0 :D0_11_0 :D0_11_1 :D0_16_0 :D0_16_1 :D0_18_0"/>
    <junction id=":D0_21_0" type="internal" x="399.20" y="109.20" incLanes=":D0_4_0 C0D0_1 E0D0_0 bottom3D0_0 bottom3D0_1" intLanes=":D0_5_0 :D0_11_0 :D0_11_1 :D0_18_0"/>
    <junction id=":D0_22_0" type="internal" x="405.44" y="100.89" incLanes=":D0_8_0 C0D0_0 C0D0_1" intLanes=":D0_1_0 :D0_1_1 :D0_3_0 :D0_11_0 :D0_11_1 :D0_13_0 :D0_14_0 :D0_15_0 :D0_16_0 :D0_16_1"/>
    <junction id=":D0_23_0" type="internal" x="409.20" y="100.80" incLanes=":D0_9_0 C0D0_0 C0D0_1 D1D0_1 bottom3D0_0" intLanes=":D0_3_0 :D0_10_0 :D0_16_0 :D0_16_1"/>
    <junction id=":D0_24_0" type="internal" x="400.89" y="94.56" incLanes=":D0_13_0 D1D0_0 D1D0_1" intLanes=":D0_0_0 :D0_1_0 :D0_1_1 :D0_6_0 :D0_6_1 :D0_8_0 :D0_16_0 :D0_16_1 :D0_18_0 :D0_19_0"/>
    <junction id=":D0_25_0" type="internal" x="400.80" y="90.80" incLanes=":D0_14_0 C0D0_0 D1D0_0 D1D0_1 E0D0_1" intLanes=":D0_1_0 :D0_1_1 :D0_8_0 :D0_15_0"/>
    <junction id=":D0_26_0" type="internal" x="394.56" y="99.11" incLanes=":D0_18_0 E0D0_0 E0D0_1" intLanes=":D0_1_0 :D0_1_1 :D0_3_0 :D0_4_0 :D0_5_0 :D0_6_0 :D0_6_1 :D0_11_0 :D0_11_1 :D0_13_0"/>
    <junction id=":D0_27_0" type="internal" x="390.80" y="99.20" incLanes=":D0_19_0 D1D0_0 E0D0_0 E0D0_1 bottom3D0_1" intLanes=":D0_0_0 :D0_6_0 :D0_6_1 :D0_13_0"/>
    <junction id=":D1_20_0" type="internal" x="399.11" y="205.44" incLanes=":D1_3_0 D0D1_0 D0D1_1" intLanes=":D1_6_0 :D1_6_1 :D1_8_0 :D1_9_0 :D1_10_0 :D1_11_0 :D1_11_1 :D1_16_0 :D1_16_1 :D1_18_0"/>
    <junction id=":D1_21_0" type="internal" x="399.20" y="209.20" incLanes=":D1_4_0 C1D1_1 D0D1_0 D0D1_1 E1D1_0" intLanes=":D1_5_0 :D1_11_0 :D1_11_1 :D1_18_0"/>
    <junction id=":D1_22_0" type="internal" x="405.44" y="200.89" incLanes=":D1_8_0 C1D1_0 C1D1_1" intLanes=":D1_1_0 :D1_1_1 :D1_3_0 :D1_11_0 :D1_11_1 :D1_13_0 :D1_14_0 :D1_15_0 :D1_16_0 :D1_16_1"/>
    <junction id=":D1_23_0" type="internal" x="409.20" y="200.80" incLanes=":D1_9_0 C1D1_0 C1D1_1 D0D1_0 D2D1_1" intLanes=":D1_3_0 :D1_10_0 :D1_16_0 :D1_16_1"/>
    <junction id=":D1_24_0" type="internal" x="400.89" y="194.56" incLanes=":D1_13_0 D2D1_0 D2D1_1" intLanes=":D1_0_0 :D1_1_0 :D1_1_1 :D1_6_0 :D1_6_1 :D1_8_0 :D1_16_0 :D1_16_1 :D1_18_0 :D1_19_0"/>
    <junction id=":D1_25_0" type="internal" x="400.80" y="190.80" incLanes=":D1_14_0 C1D1_0 D2D1_0 D2D1_1 E1D1_1" intLanes=":D1_1_0 :D1_1_1 :D1_8_0 :D1_15_0"/>
    <junction id=":D1_26_0" type="internal" x="394.56" y="199.11" incLanes=":D1_18_0 E1D1_0 E1D1_1" intLanes=":D1_1_0 :D1_1_1 :D1_3_0 :D1_4_0 :D1_5_0 :D1_6_0 :D1_6_1 :D1_11_0 :D1_11_1 :D1_13_0"/>
    <junction id=":D1_27_0" type="internal" x="390.80" y="199.20" incLanes=":D1_19_0 D0D1_1 D2D1_0 E1D1_0 E1D1_1" intLanes=":D1_0_0 :D1_6_0 :D1_6_1 :D1_13_0"/>
    <junction id=":D2_20_0" type="internal" x="399.11" y="305.44" incLanes=":D2_3_0 D1D2_0 D1D2_1" intLanes=":D2_6_0 :D2_6_1 :D2_8_0 :D2_9_0 :D2_10_0 :D2_11_0 :D2_11_1 :D2_16_0 :D2_16_1 :D2_18_0"/>
    <junction id=":D2_21_0" type="internal" x="399.20" y="309.20" incLanes=":D2_4_0 C2D2_1 D1D2_0 D1D2_1 E2D2_0" intLanes=":D2_5_0 :D2_11_0 :D2_11_1 :D2_18_0"/>
    <junction id=":D2_22_0" type="internal" x="405.44" y="300.89" incLanes=":D2_8_0 C2D2_0 C2D2_1" intLanes=":D2_1_0 :D2_1_1 :D2_3_0 :D2_11_0 :D2_11_1 :D2_13_0 :D2_14_0 :D2_15_0 :D2_16_0 :D2_16_1"/>
    <junction id=":D2_23_0" type="internal" x="409.20" y="300.80" incLanes=":D2_9_0 C2D2_0 C2D2_1 D1D2_0 D3D2_1" intLanes=":D2_3_0 :D2_10_0 :D2_16_0 :D2_16_1"/>
    <junction id=":D2_24_0" type="internal" x="400.89" y="294.56" incLanes=":D2_13_0 D3D2_0 D3D2_1" intLanes=":D2_0_0 :D2_1_0 :D2_1_1 :D2_6_0 :D2_6_1 :D2_8_0 :D2_16_0 :D2_16_1 :D2_18_0 :D2_19_0"/>
    <junction id=":D2_25_0" type="internal" x="400.80" y="290.80" incLanes=":D2_14_0 C2D2_0 D3D2_0 D3D2_1 E2D2_1" intLanes=":D2_1_0 :D2_1_1 :D2_8_0 :D2_15_0"/>
    <junction id=":D2_26_0" type="internal" x="394.56" y="299.11" incLanes=":D2_18_0 E2D2_0 E2D2_1" intLanes=":D2_1_0 :D2_1_1 :D2_3_0 :D2_4_0 :D2_5_0 :D2_6_0 :D2_6_1 :D2_11_0 :D2_11_1 :D2_13_0"/>
    <junction id=":D2_27_0" type="internal" x="390.80" y="299.20" incLanes=":D2_19_0 D1D2_1 D3D2_0 E2D2_0 E2D2_1" intLanes=":D2_0_0 :D2_6_0 :D2_6_1 :D2_13_0"/>
    <junction id=":D3_20_0" type="internal" x="399.11" y="405.44" incLanes=":D3_3_0 D2D3_0 D2D3_1" intLanes=":D3_6_0 :D3_6_1 :D3_8_0 :D3_9_0 :D3_10_0 :D3_11_0 :D3_11_1 :D3_16_0 :D3_16_1 :D3_18_0"/>
    <junction id=":D3_21_0" type="internal" x="399.20" y="409.20" incLanes=":D3_4_0 C3D3_1 D2D3_0 D2D3_1 E3D3_0" intLanes=":D3_5_0 :D3_11_0 :D3_11_1 :D3_18_0"/>
    <junction id=":D3_22_0" type="internal" x="405.44" y="400.89" incLanes=":D3_8_0 C3D3_0 C3D3_1" intLanes=":D3_1_0 :D3_1_1 :D3_3_0 :D3_11_0 :D3_11_1 :D3_13_0 :D3_14_0 :D3_15_0 :D3_16_0 :D3_16_1"/>
    <junction id=":D3_23_0" type="internal" x="409.20" y="400.80" incLanes=":D3_9_0 C3D3_0 C3D3_1 D2D3_0 D4D3_1" intLanes=":D3_3_0 :D3_10_0 :D3_16_0 :D3_16_1"/>
    <junction id=":D3_24_0" type="internal" x="400.89" y="394.56" incLanes=":D3_13_0 D4D3_0 D4D3_1" intLanes=":D3_0_0 :D3_1_0 :D3_1_1 :D3_6_0 :D3_6_1 :D3_8_0 :D3_16_0 :D3_16_1 :D3_18_0 :D3_19_0"/>
    <junction id=":D3_25_0" type="internal" x="400.80" y="390.80" incLanes=":D3_14_0 C3D3_0 D4D3_0 D4D3_1 E3D3_1" intLanes=":D3_1_0 :D3_1_1 :D3_8_0 :D3_15_0"/>
    <junction id=":D3_26_0" type="internal" x="394.56" y="399.11" incLanes=":D3_18_0 E3D3_0 E3D3_1" intLanes=":D3_1_0 :D3_1_1 :D3_3_0 :D3_4_0 :D3_5_0 :D3_6_0 :D3_6_1 :D3_11_0 :D3_11_1 :D3_13_0"/>
    <junction id=":D3_27_0" type="internal" x="390.80" y="399.20" incLanes=":D3_19_0 D2D3_1 D4D3_0 E3D3_0 E3D3_1" intLanes=":D3_0_0 :D3_6_0 :D3_6_1 :D3_13_0"/>
    <junction id=":D4_20_0" type="internal" x="399.11" y="505.44" incLanes=":D4_3_0 D3D4_0 D3D4_1" intLanes=":D4_6_0 :D4_6_1 :D4_8_0 :D4_9_0 :D4_10_0 :D4_11_0 :D4_11_1 :D4_16_0 :D4_16_1 :D4_18_0"/>
    <junction id=":D4_21_0" type="internal" x="399.20" y="509.20" incLanes=":D4_4_0 C4D4_1 D3D4_0 D3D4_1 E4D4_0" intLanes=":D4_5_0 :D4_11_0 :D4_11_1 :D4_18_0"/>
    <junction id=":D4_22_0" type="internal" x="405.44" y="500.89" incLanes=":D4_8_0 C4D4_0 C4D4_1" intLanes=":D4_1_0 :D4_1_1 :D4_3_0 :D4_11_0 :D4_11_1 :D4_13_0 :D4_14_0 :D4_15_0 :D4_16_0 :D4_16_1"/>
    <junction id=":D4_23_0" type="internal" x="409.20" y="500.80" incLanes=":D4_9_0 C4D4_0 C4D4_1 D3D4_0 top3D4_1" intLanes=":D4_3_0 :D4_10_0 :D4_16_0 :D4_16_1"/>
    <junction id=":D4_24_0" type="internal" x="400.89" y="494.56" incLanes=":D4_13_0 top3D4_0 top3D4_1" intLanes=":D4_0_0 :D4_1_0 :D4_1_1 :D4_6_0 :D4_6_1 :D4_8_0 :D4_16_0 :D4_16_1 :D4_18_0 :D4_19_0"/>
    <junction id=":D4_25_0" type="internal" x="400.80" y="490.80" incLanes=":D4_14_0 C4D4_0 E4D4_1 top3D4_0 top3D4_1" intLanes=":D4_1_0 :D4_1_1 :D4_8_0 :D4_15_0"/>
    <junction id=":D4_26_0" type="internal" x="394.56" y="499.11" incLanes=":D4_18_0 E4D4_0 E4D4_1" intLanes=":D4_1_0 :D4_1_1 :D4_3_0 :D4_4_0 :D4_5_0 :D4_6_0 :D4_6_1 :D4_11_0 :D4_11_1 :D4_13_0"/>
    <junction id=":D4_27_0" type="internal" x="390.80" y="499.20" incLanes=":D4_19_0 D3D4_1 E4D4_0 E4D4_1 top3D4_0" intLanes=":D4_0_0 :D4_6_0 :D4_6_1 :D4_13_0"/>
    <junction id=":E0_20_0" type="internal" x="499.11" y="105.44" incLanes=":E0_3_0 bottom4E0_0 bottom4E0_1" intLanes=":E0_6_0 :E0_6_1 :E0_8_0 :E0_9_0 :E0_10_0 :E0_11_0 :E0_11_1 :E0_16_0 :E0_16_1 :E0_18_0"/>
    <junction id=":E0_21_0" type="internal" x="499.20" y="109.20" incLanes=":E0_4_0 D0E0_1 bottom4E0_0 bottom4E0_1 right0E0_0" intLanes=":E0_5_0 :E0_11_0 :E0_11_1 :E0_18_0"/>
    <junction id=":E0_22_0" type="internal" x="505.44" y="100.89" incLanes=":E0_8_0 D0E0_0 D0E0_1" intLanes=":E0_1_0 :E0_1_1 :E0_3_0 :E0_11_0 :E0_11_1 :E0_13_0 :E0_14_0 :E0_15_0 :E0_16_0 :E0_16_1"/>
    <junction id=":E0_23_0" type="internal" x="509.20" y="100.80" incLanes=":E0_9_0 D0E0_0 D0E0_1 E1E0_1 bottom4E0_0" intLanes=":E0_3_0 :E0_10_0 :E0_16_0 :E0_16_1"/>
    <junction id=":E0_24_0" type="internal" x="500.89" y="94.56" incLanes=":E0_13_0 E1E0_0 E1E0_1" intLanes=":E0_0_0 :E0_1_0 :E0_1_1 :E0_6_0 :E0_6_1 :E0_8_0 :E0_16_0 :E0_16_1 :E0_18_0 :E0_19_0"/>
    <junction id=":E0_25_0" type="internal" x="500.80" y="90.80" incLanes=":E0_14_0 D0E0_0 E1E0_0 E1E0_1 right0E0_1" intLanes=":E0_1_0 :E0_1_1 :E0_8_0 :E0_15_0"/>
    <junction id=":E0_26_0" type="internal" x="494.56" y="99.11" incLanes=":E0_18_0 right0E0_0 right0E0_1" intLanes=":E0_1_0 :E0_1_1 :E0_3_0 :E0_4_0 :E0_5_0 :E0_6_0 :E0_6_1 :E0_11_0 :E0_11_1 :E0_13_0"/>
    <junction id=":E0_27_0" type="internal" x="490.80" y="99.20" incLanes=":E0_19_0 E1E0_0 bottom4E0_1 right0E0_0 right0E0_1" intLanes=":E0_0_0 :E0_6_0 :E0_6_1 :E0_13_0"/>
    <junction id=":E1_20_0" type="internal" x="499.11" y="205.44" incLanes=":E1_3_0 E0E1_0 E0E1_1" intLanes=":E1_6_0 :E1_6_1 :E1_8_0 :E1_9_0 :E1_10_0 :E1_11_0 :E1_11_1 :E1_16_0 :E1_16_1 :E1_18_0"/>
    <junction id=":E1_21_0" type="internal" x="499.20" y="209.20" incLanes=":E1_4_0 D1E1_1 E0E1_0 E0E1_1 right1E1_0" intLanes=":E1_5_0 :E1_11_0 :E1_11_1 :E1_18_0"/>
    <junction id=":E1_22_0" type="internal" x="505.44" y="200.89" incLanes=":E1_8_0 D1E1_0 D1E1_1" intLanes=":E1_1_0 :E1_1_1 :E1_3_0 :E1_11_0 :E1_11_1 :E1_13_0 :E1_14_0 :E1_15_0 :E1_16_0 :E1_16_1"/>
    <junction id=":E1_23_0" type="internal" x="509.20" y="200.80" incLanes=":E1_9_0 D1E1_0 D1E1_1 E0E1_0 E2E1_1" intLanes=":E1_3_0 :E1_10_0 :E1_16_0 :E1_16_1"/>
    <junction id=":E1_24_0" type="internal" x="500.89" y="194.56" incLanes=":E1_13_0 E2E1_0 E2E1_1" intLanes=":E1_0_0 :E1_1_0 :E1_1_1 :E1_6_0 :E1_6_1 :E1_8_0 :E1_16_0 :E1_16_1 :E1_18_0 :E1_19_0"/>
    <junction id=":E1_25_0" type="internal" x="500.80" y="190.80" incLanes=":E1_14_0 D1E1_0 E2E1_0 E2E1_1 right1E1_1" intLanes=":E1_1_0 :E1_1_1 :E1_8_0 :E1_15_0"/>
    <junction id=":E1_26_0" type="internal" x="494.56" y="199.11" incLanes=":E1_18_0 right1E1_0 right1E1_1" intLanes=":E1_1_0 :E1_1_1 :E1_3_0 :E1_4_0 :E1_5_0 :E1_6_0 :E1_6_1 :E1_11_0 :E1_11_1 :E1_13_0"/>
    <junction id=":E1_27_0" type="internal" x="490.80" y="199.20" incLanes=":E1_19_0 E0E1_1 E2E1_0 right1E1_0 right1E1_1" intLanes=":E1_0_0 :E1_6_0 :E1_6_1 :E1_13_0"/>
    <junction id=":E2_20_0" type="internal" x="499.11" y="305.44" incLanes=":E2_3_0 E1E2_0 E1E2_1" intLanes=":E2_6_0 :E2_6_1 :E2_8_0 :E2_9_0 :E2_10_0 :E2_11_0 :E2_11_1 :E2_16_0 :E2_16_1 :E2_18_0"/>
    <junction id=":E2_21_0" type="internal" x="499.20" y="309.20" incLanes=":E2_4_0 D2E2_1 E1E2_0 E1E2_1 right2E2_0" intLanes=":E2_5_0 :E2_11_0 :E2_11_1 :E2_18_0"/>
    <junction id=":E2_22_0" type="internal" x="505.44" y="300.89" incLanes=":E2_8_0 D2E2_0 D2E2_1" intLanes=":E2_1_0 :E2_1_1 :E2_3_0 :E2_11_0 :E2_11_1 :E2_13_0 :E2_14_0 :E2_15_0 :E2_16_0 :E2_16_1"/>
    <junction id=":E2_23_0" type="internal" x="509.20" y="300.80" incLanes=":E2_9_0 D2E2_0 D2E2_1 E1E2_0 E3E2_1" intLanes=":E2_3_0 :E2_10_0 :E2_16_0 :E2_16_1"/>
    <junction id=":E2_24_0" type="internal" x="500.89" y="294.56" incLanes=":E2_13_0 E3E2_0 E3E2_1" intLanes=":E2_0_0 :E2_1_0 :E2_1_1 :E2_6_0 :E2_6_1 :E2_8_0 :E2_16_0 :E2_16_1 :E2_18_0 :E2_19_0"/>
    <junction id=":E2_25_0" type="internal" x="500.80" y="290.80" incLanes=":E2_14_0 D2E2_0 E3E2_0 E3E2_1 right2E2_1" intLanes=":E2_1_0 :E2_1_1 :E2_8_0 :E2_15_0"/>
    <junction id=":E2_26_0" type="internal" x="494.56" y="299.11" incLanes=":E2_18_0 right2E2_0 right2E2_1" intLanes=":E2_1_0 :E2_1_1 :E2_3_0 :E2_4_0 :E2_5_0 :E2_6_0 :E2_6_1 :E2_11_0 :E2_11_1 :E2_13_0"/>
    <junction id=":E2_27_0" type="internal" x="490.80" y="299.20" incLanes=":E2_19_0 E1E2_1 E3E2_0 right2E2_0 right2E2_1" intLanes=":E2_0_0 :E2_6_0 :E2_6_1 :E2_13_0"/>
    <junction id=":E3_20_0" type="internal" x="499.11" y="405.44" incLanes=":E3_3_0 E2E3_0 E2E3_1" intLanes=":E3_6_0 :E3_6_1 :E3_8_0 :E3_9_0 :E3_10_0 :E3_11_0 :E3_11_1 :E3_16_0 :E3_16_1 :E3_18_0"/>
    <junction id=":E3_21_0" type="internal" x="499.20" y="409.20" incLanes=":E3_4_0 D3E3_1 E2E3_0 E2E3_1 right3E3_0" intLanes=":E3_5_0 :E3_11_0 :E3_11_1 :E3_18_0"/>
    <junction id=":E3_22_0" type="internal" x="505.44" y="400.89" incLanes=":E3_8_0 D3E3_0 D3E3_1" intLanes=":E3_1_0 :E3_1_1 :E3_3_0 :E3_11_0 :E3_11_1 :E3_13_0 :E3_14_0 :E3_15_0 :E3_16_0 :E3_16_1"/>
    <junction id=":E3_23_0" type="internal" x="509.20" y="400.80" incLanes=":E3_9_0 D3E3_0 D3E3_1 E2E3_0 E4E3_1" intLanes=":E3_3_0 :E3_10_0 :E3_16_0 :E3_16_1"/>
    <junction id=":E3_24_0" type="internal" x="500.89" y="394.56" incLanes=":E3_13_0 E4E3_0 E4E3_1" intLanes=":E3_0_0 :E3_1_0 :E3_1_1 :E3_6_0 :E3_6_1 :E3_8_0 :E3_16_0 :E3_16_1 :E3_18_0 :E3_19_0"/>
    <junction id=":E3_25_0" type="internal" x="500.80" y="390.80" incLanes=":E3_14_0 D3E3_0 E4E3_0 E4E3_1 right3E3_1" intLanes=":E3_1_0 :E3_1_1 :E3_8_0 :E3_15_0"/>
    <junction id=":E3_26_0" type="internal" x="494.56" y="399.11" incLanes=":E3_18_0 right3E3_0 right3E3_1" intLanes=":E3_1_0 :E3_1_1 :E3_3_0 :E3_4_0 :E3_5_0 :E3_6_0 :E3_6_1 :E3_11_0 :E3_11_1 :E3_13_0"/>
    <junction id=":E3_27_0" type="internal" x="490.80" y="399.20" incLanes=":E3_19_0 E2E3_1 E4E3_0 right3E3_0 right3E3_1" intLanes=":E3_0_0 :E3_6_0 :E3_6_1 :E3_13_0"/>
    <junction id=":E4_20_0" type="internal" x="499.11" y="505.44" incLanes=":E4_3_0 E3E4_0 E3E4_1" intLanes=":E4_6_0 :E4_6_1 :E4_8_0 :E4_9_0 :E4_10_0 :E4_11_0 :E4_11_1 :E4_16_0 :E4_16_1 :E4_18_0"/>
    <junction id=":E4_21_0" type="internal" x="499.20" y="509.20" incLanes=":E4_4_0 D4E4_1 E3E4_0 E3E4_1 right4E4_0" intLanes=":E4_5_0 :E4_11_0 :E4_11_1 :E4_18_0"/>
    <junction id=":E4_22_0" type="internal" x="505.44" y="500.89" incLanes=":E4_8_0 D4E4_0 D4E4_1" intLanes=":E4_1_0 :E4_1_1 :E4_3_0 :E4_11_0 :E4_11_1 :E4_13_0 :E4_14_0 :E4_15_0 :E4_16_0 :E4_16_1"/>
    <junction id=":E4_23_0" type="internal" x="509.20" y="500.80" incLanes=":E4_9_0 D4E4_0 D4E4_1 E3E4_0 top4E4_1" intLanes=":E4_3_0 :E4_10_0 :E4_16_0 :E4_16_1"/>
    <junction id=":E4_24_0" type="internal" x="500.89" y="494.56" incLanes=":E4_13_0 top4E4_0 top4E4_1" intLanes=":E4_0_0 :E4_1_0 :E4_1_1 :E4_6_0 :E4_6_1 :E4_8_0 :E4_16_0 :E4_16_1 :E4_18_0 :E4_19_0"/>
    <junction id=":E4_25_0" type="internal" x="500.80" y="490.80" incLanes=":E4_14_0 D4E4_0 right4E4_1 top4E4_0 top4E4_1" intLanes=":E4_1_0 :E4_1_1 :E4_8_0 :E4_15_0"/>
    <junction id=":E4_26_0" type="internal" x="494.56" y="499.11" incLanes=":E4_18_0 right4E4_0 right4E4_1" intLanes=":E4_1_0 :E4_1_1 :E4_3_0 :E4_4_0 :E4_5_0 :E4_6_0 :E4_6_1 :E4_11_0 :E4_11_1 :E4_13_0"/>
    <junction id=":E4_27_0" type="internal" x="490.80" y="499.20" incLanes=":E4_19_0 E3E4_1 right4E4_0 right4E4_1 top4E4_0" intLanes=":E4_0_0 :E4_6_0 :E4_6_1 :E4_13_0"/>

    <connection from="A0A1" to="A1B1" fromLane="0" toLane="0" via=":A1_10_0" tl="A1" linkIndex="10" dir="r" state="O"/>
    <connection from="A0A1" to="A1A2" fromLane="0" toLane="0" via=":A1_11_0" tl="A1" linkIndex="11" dir="s" state="O"/>
    <connection from="A0A1" to="A1A2" fromLane="1" toLane="1" via=":A1_11_1" tl="A1" linkIndex="12" dir="s" state="O"/>
    <connection from="A0A1" to="A1left1" fromLane="1" toLane="1" via=":A1_13_0" tl="A1" linkIndex="13" dir="l" state="o"/>
    <connection from="A0A1" to="A1A0" fromLane="1" toLane="1" via=":A1_14_0" tl="A1" linkIndex="14" dir="t" state="o"/>
    <connection from="A0B0" to="B0bottom1" fromLane="0" toLane="0" via=":B0_15_0" tl="B0" linkIndex="15" dir="r" state="o"/>
    <connection from="A0B0" to="B0C0" fromLane="0" toLane="0" via=":B0_16_0" tl="B0" linkIndex="16" dir="s" state="o"/>
    <connection from="A0B0" to="B0C0" fromLane="1" toLane="1" via=":B0_16_1" tl="B0" linkIndex="17" dir="s" state="o"/>
    <connection from="A0B0" to="B0B1" fromLane="1" toLane="1" via=":B0_18_0" tl="B0" linkIndex="18" dir="l" state="o"/>
    <connection from="A0B0" to="B0A0" fromLane="1" toLane="1" via=":B0_19_0" tl="B0" linkIndex="19" dir="t" state="o"/>
    <connection from="A0bottom0" to="bottom0A0" fromLane="1" toLane="1" via=":bottom0_0_0" dir="t" state="M"/>
    <connection from="A0left0" to="left0A0" fromLane="1" toLane="1" via=":left0_0_0" dir="t" state="M"/>
    <connection from="A1A0" to="A0left0" fromLane="0" toLane="0" via=":A0_0_0" tl="A0" linkIndex="0" dir="r" state="O"/>
    <connection from="A1A0" to="A0bottom0" fromLane="0" toLane="0" via=":A0_1_0" tl="A0" linkIndex="1" dir="s" state="O"/>
    <connection from="A1A0" to="A0bottom0" fromLane="1" toLane="1" via=":A0_1_1" tl="A0" linkIndex="2" dir="s" state="O"/>
    <connection from="A1A0" to="A0B0" fromLane="1" toLane="1" via=":A0_3_0" tl="A0" linkIndex="3" dir="l" state="o"/>
    <connection from="A1A0" to="A0A1" fromLane="1" toLane="1" via=":A0_4_0" tl="A0" linkIndex="4" dir="t" state="o"/>
    <connection from="A1A2" to="A2B2" fromLane="0" toLane="0" via=":A2_10_0" tl="A2" linkIndex="10" dir="r" state="O"/>
    <connection from="A1A2" to="A2A3" fromLane="0" toLane="0" via=":A2_11_0" tl="A2" linkIndex="11" dir="s" state="O"/>
    <connection from="A1A2" to="A2A3" fromLane="1" toLane="1" via=":A2_11_1" tl="A2" linkIndex="12" dir="s" state="O"/>
    <connection from="A1A2" to="A2left2" fromLane="1" toLane="1" via=":A2_13_0" tl="A2" linkIndex="13" dir="l" state="o"/>
    <connection from="A1A2" to="A2A1" fromLane="1" toLane="1" via=":A2_14_0" tl="A2" linkIndex="14" dir="t" state="o"/>
    <connection from="A1B1" to="B1B0" fromLane="0" toLane="0" via=":B1_15_0" tl="B1" linkIndex="15" dir="r" state="o"/>
    <connection from="A1B1" to="B1C1" fromLane="0" toLane="0" via=":B1_16_0" tl="B1" linkIndex="16" dir="s" state="o"/>
    <connection from="A1B1" to="B1C1" fromLane="1" toLane="1" via=":B1_16_1" tl="B1" linkIndex="17" dir="s" state="o"/>
    <connection from="A1B1" to="B1B2" fromLane="1" toLane="1" via=":B1_18_0" tl="B1" linkIndex="18" dir="l" state="o"/>
    <connection from="A1B1" to="B1A1" fromLane="1" toLane="1" via=":B1_19_0" tl="B1" linkIndex="19" dir="t" state="o"/>
    <connection from="A1left1" to="left1A1" fromLane="1" toLane="1" via=":left1_0_0" dir="t" state="M"/>
    <connection from="A2A1" to="A1left1" fromLane="0" toLane="0" via=":A1_0_0" tl="A1" linkIndex="0" dir="r" state="O"/>
    <connection from="A2A1" to="A1A0" fromLane="0" toLane="0" via=":A1_1_0" tl="A1" linkIndex="1" dir="s" state="O"/>
    <connection from="A2A1" to="A1A0" fromLane="1" toLane="1" via=":A1_1_1" tl="A1" linkIndex="2" dir="s" state="O"/>
    <connection from="A2A1" to="A1B1" fromLane="1" toLane="1" via=":A1_3_0" tl="A1" linkIndex="3" dir="l" state="o"/>
    <connection from="A2A1" to="A1A2" fromLane="1" toLane="1" via=":A1_4_0" tl="A1" linkIndex="4" dir="t" state="o"/>
    <connection from="A2A3" to="A3B3" fromLane="0" toLane="0" via=":A3_10_0" tl="A3" linkIndex="10" dir="r" state="O"/>
    <connection from="A2A3" to="A3A4" fromLane="0" toLane="0" via=":A3_11_0" tl="A3" linkIndex="11" dir="s" state="O"/>
    <connection from="A2A3" to="A3A4" fromLane="1" toLane="1" via=":A3_11_1" tl="A3" linkIndex="12" dir="s" state="O"/>
    <connection from="A2A3" to="A3left3" fromLane="1" toLane="1" via=":A3_13_0" tl="A3" linkIndex="13" dir="l" state="o"/>
    <connection from="A2A3" to="A3A2" fromLane="1" toLane="1" via=":A3_14_0" tl="A3" linkIndex="14" dir="t" state="o"/>
    <connection from="A2B2" to="B2B1" fromLane="0" toLane="0" via=":B2_15_0" tl="B2" linkIndex="15" dir="r" state="o"/>
    <connection from="A2B2" to="B2C2" fromLane="0" toLane="0" via=":B2_16_0" tl="B2" linkIndex="16" dir="s" state="o"/>
    <connection from="A2B2" to="B2C2" fromLane="1" toLane="1" via=":B2_16_1" tl="B2" linkIndex="17" dir="s" state="o"/>
    <connection from="A2B2" to="B2B3" fromLane="1" toLane="1" via=":B2_18_0" tl="B2" linkIndex="18" dir="l" state="o"/>
    <connection from="A2B2" to="B2A2" fromLane="1" toLane="1" via=":B2_19_0" tl="B2" linkIndex="19" dir="t" state="o"/>
    <connection from="A2left2" to="left2A2" fromLane="1" toLane="1" via=":left2_0_0" dir="t" state="M"/>
    <connection from="A3A2" to="A2left2" fromLane="0" toLane="0" via=":A2_0_0" tl="A2" linkIndex="0" dir="r" state="O"/>
    <connection from="A3A2" to="A2A1" fromLane="0" toLane="0" via=":A2_1_0" tl="A2" linkIndex="1" dir="s" state="O"/>
    <connection from="A3A2" to="A2A1" fromLane="1" toLane="1" via=":A2_1_1" tl="A2" linkIndex="2" dir="s" state="O"/>
    <connection from="A3A2" to="A2B2" fromLane="1" toLane="1" via=":A2_3_0" tl="A2" linkIndex="3" dir="l" state="o"/>
    <connection from="A3A2" to="A2A3" fromLane="1" toLane="1" via=":A2_4_0" tl="A2" linkIndex="4" dir="t" state="o"/>
    <connection from="A3A4" to="A4B4" fromLane="0" toLane="0" via=":A4_10_0" tl="A4" linkIndex="10" dir="r" state="O"/>
    <connection from="A3A4" to="A4top0" fromLane="0" toLane="0" via=":A4_11_0" tl="A4" linkIndex="11" dir="s" state="O"/>
    <connection from="A3A4" to="A4top0" fromLane="1" toLane="1" via=":A4_11_1" tl="A4" linkIndex="12" dir="s" state="O"/>
    <connection from="A3A4" to="A4left4" fromLane="1" toLane="1" via=":A4_13_0" tl="A4" linkIndex="13" dir="l" state="o"/>
    <connection from="A3A4" to="A4A3" fromLane="1" toLane="1" via=":A4_14_0" tl="A4" linkIndex="14" dir="t" state="o"/>
    <connection from="A3B3" to="B3B2" fromLane="0" toLane="0" via=":B3_15_0" tl="B3" linkIndex="15" dir="r" state="o"/>
    <connection from="A3B3" to="B3C3" fromLane="0" toLane="0" via=":B3_16_0" tl="B3" linkIndex="16" dir="s" state="o"/>
    <connection from="A3B3" to="B3C3" fromLane="1" toLane="1" via=":B3_16_1" tl="B3" linkIndex="17" dir="s" state="o"/>
    <connection from="A3B3" to="B3B4" fromLane="1" toLane="1" via=":B3_18_0" tl="B3" linkIndex="18" dir="l" state="o"/>
    <connection from="A3B3" to="B3A3" fromLane="1" toLane="1" via=":B3_19_0" tl="B3" linkIndex="19" dir="t" state="o"/>
    <connection from="A3left3" to="left3A3" fromLane="1" toLane="1" via=":left3_0_0" dir="t" state="M"/>
    <connection from="A4A3" to="A3left3" fromLane="0" toLane="0" via=":A3_0_0" tl="A3" linkIndex="0" dir="r" state="O"/>
    <connection from="A4A3" to="A3A2" fromLane="0" toLane="0" via=":A3_1_0" tl="A3" linkIndex="1" dir="s" state="O"/>
    <connection from="A4A3" to="A3A2" fromLane="1" toLane="1" via=":A3_1_1" tl="A3" linkIndex="2" dir="s" state="O"/>
    <connection from="A4A3" to="A3B3" fromLane="1" toLane="1" via=":A3_3_0" tl="A3" linkIndex="3" dir="l" state="o"/>
    <connection from="A4A3" to="A3A4" fromLane="1" toLane="1" via=":A3_4_0" tl="A3" linkIndex="4" dir="t" state="o"/>
    <connection from="A4B4" to="B4B3" fromLane="0" toLane="0" via=":B4_15_0" tl="B4" linkIndex="15" dir="r" state="o"/>
    <connection from="A4B4" to="B4C4" fromLane="0" toLane="0" via=":B4_16_0" tl="B4" linkIndex="16" dir="s" state="o"/>
    <connection from="A4B4" to="B4C4" fromLane="1" toLane="1" via=":B4_16_1" tl="B4" linkIndex="17" dir="s" state="o"/>
    <connection from="A4B4" to="B4top1" fromLane="1" toLane="1" via=":B4_18_0" tl="B4" linkIndex="18" dir="l" state="o"/>
    <connection from="A4B4" to="B4A4" fromLane="1" toLane="1" via=":B4_19_0" tl="B4" linkIndex="19" dir="t" state="o"/>
    <connection from="A4left4" to="left4A4" fromLane="1" toLane="1" via=":left4_0_0" dir="t" state="M"/>
    <connection from="A4top0" to="top0A4" fromLane="1" toLane="1" via=":top0_0_0" dir="t" state="M"/>
    <connection from="B0A0" to="A0A1" fromLane="0" toLane="0" via=":A0_5_0" tl="A0" linkIndex="5" dir="r" state="o"/>
    <connection from="B0A0" to="A0left0" fromLane="0" toLane="0" via=":A0_6_0" tl="A0" linkIndex="6" dir="s" state="o"/>
    <connection from="B0A0" to="A0left0" fromLane="1" toLane="1" via=":A0_6_1" tl="A0" linkIndex="7" dir="s" state="o"/>
    <connection from="B0A0" to="A0bottom0" fromLane="1" toLane="1" via=":A0_8_0" tl="A0" linkIndex="8" dir="l" state="o"/>
    <connection from="B0A0" to="A0B0" fromLane="1" toLane="1" via=":A0_9_0" tl="A0" linkIndex="9" dir="t" state="o"/>
    <connection from="B0B1" to="B1C1" fromLane="0" toLane="0" via=":B1_10_0" tl="B1" linkIndex="10" dir="r" state="O"/>
    <connection from="B0B1" to="B1B2" fromLane="0" toLane="0" via=":B1_11_0" tl="B1" linkIndex="11" dir="s" state="O"/>
    <connection from="B0B1" to="B1B2" fromLane="1" toLane="1" via=":B1_11_1" tl="B1" linkIndex="12" dir="s" state="O"/>
    <connection from="B0B1" to="B1A1" fromLane="1" toLane="1" via=":B1_13_0" tl="B1" linkIndex="13" dir="l" state="o"/>
    <connection from="B0B1" to="B1B0" fromLane="1" toLane="1" via=":B1_14_0" tl="B1" linkIndex="14" dir="t" state="o"/>
    <connection from="B0C0" to="C0bottom2" fromLane="0" toLane="0" via=":C0_15_0" tl="C0" linkIndex="15" dir="r" state="o"/>
    <connection from="B0C0" to="C0D0" fromLane="0" toLane="0" via=":C0_16_0" tl="C0" linkIndex="16" dir="s" state="o"/>
    <connection from="B0C0" to="C0D0" fromLane="1" toLane="1" via=":C0_16_1" tl="C0" linkIndex="17" dir="s" state="o"/>
    <connection from="B0C0" to="C0C1" fromLane="1" toLane="1" via=":C0_18_0" tl="C0" linkIndex="18" dir="l" state="o"/>
    <connection from="B0C0" to="C0B0" fromLane="1" toLane="1" via=":C0_19_0" tl="C0" linkIndex="19" dir="t" state="o"/>
    <connection from="B0bottom1" to="bottom1B0" fromLane="1" toLane="1" via=":bottom1_0_0" dir="t" state="M"/>
    <connection from="B1A1" to="A1A2" fromLane="0" toLane="0" via=":A1_5_0" tl="A1" linkIndex="5" dir="r" state="o"/>
    <connection from="B1A1" to="A1left1" fromLane="0" toLane="0" via=":A1_6_0" tl="A1" linkIndex="6" dir="s" state="o"/>
    <connection from="B1A1" to="A1left1" fromLane="1" toLane="1" via=":A1_6_1" tl="A1" linkIndex="7" dir="s" state="o"/>
    <connection from="B1A1" to="A1A0" fromLane="1" toLane="1" via=":A1_8_0" tl="A1" linkIndex="8" dir="l" state="o"/>
    <connection from="B1A1" to="A1B1" fromLane="1" toLane="1" via=":A1_9_0" tl="A1" linkIndex="9" dir="t" state="o"/>
    <connection from="B1B0" to="B0A0" fromLane="0" toLane="0" via=":B0_0_0" tl="B0" linkIndex="0" dir="r" state="O"/>
    <connection from="B1B0" to="B0bottom1" fromLane="0" toLane="0" via=":B0_1_0" tl="B0" linkIndex="1" dir="s" state="O"/>
    <connection from="B1B0" to="B0bottom1" fromLane="1" toLane="1" via=":B0_1_1" tl="B0" linkIndex="2" dir="s" state="O"/>
    <connection from="B1B0" to="B0C0" fromLane="1" toLane="1" via=":B0_3_0" tl="B0" linkIndex="3" dir="l" state="o"/>
    <connection from="B1B0" to="B0B1" fromLane="1" toLane="1" via=":B0_4_0" tl="B0" linkIndex="4" dir="t" state="o"/>
    <connection from="B1B2" to="B2C2" fromLane="0" toLane="0" via=":B2_10_0" tl="B2" linkIndex="10" dir="r" state="O"/>
    <connection from="B1B2" to="B2B3" fromLane="0" toLane="0" via=":B2_11_0" tl="B2" linkIndex="11" dir="s" state="O"/>
    <connection from="B1B2" to="B2B3" fromLane="1" toLane="1" via=":B2_11_1" tl="B2" linkIndex="12" dir="s" state="O"/>
    <connection from="B1B2" to="B2A2" fromLane="1" toLane="1" via=":B2_13_0" tl="B2" linkIndex="13" dir="l" state="o"/>
    <connection from="B1B2" to="B2B1" fromLane="1" toLane="1" via=":B2_14_0" tl="B2" linkIndex="14" dir="t" state="o"/>
    <connection from="B1C1" to="C1C0" fromLane="0" toLane="0" via=":C1_15_0" tl="C1" linkIndex="15" dir="r" state="o"/>
    <connection from="B1C1" to="C1D1" fromLane="0" toLane="0" via=":C1_16_0" tl="C1" linkIndex="16" dir="s" state="o"/>
    <connection from="B1C1" to="C1D1" fromLane="1" toLane="1" via=":C1_16_1" tl="C1" linkIndex="17" dir="s" state="o"/>
    <connection from="B1C1" to="C1C2" fromLane="1" toLane="1" via=":C1_18_0" tl="C1" linkIndex="18" dir="l" state="o"/>
    <connection from="B1C1" to="C1B1" fromLane="1" toLane="1" via=":C1_19_0" tl="C1" linkIndex="19" dir="t" state="o"/>
    <connection from="B2A2" to="A2A3" fromLane="0" toLane="0" via=":A2_5_0" tl="A2" linkIndex="5" dir="r" state="o"/>
    <connection from="B2A2" to="A2left2" fromLane="0" toLane="0" via=":A2_6_0" tl="A2" linkIndex="6" dir="s" state="o"/>
    <connection from="B2A2" to="A2left2" fromLane="1" toLane="1" via=":A2_6_1" tl="A2" linkIndex="7" dir="s" state="o"/>
    <connection from="B2A2" to="A2A1" fromLane="1" toLane="1" via=":A2_8_0" tl="A2" linkIndex="8" dir="l" state="o"/>
    <connection from="B2A2" to="A2B2" fromLane="1" toLane="1" via=":A2_9_0" tl="A2" linkIndex="9" dir="t" state="o"/>
    <connection from="B2B1" to="B1A1" fromLane="0" toLane="0" via=":B1_0_0" tl="B1" linkIndex="0" dir="r" state="O"/>
    <connection from="B2B1" to="B1B0" fromLane="0" toLane="0" via=":B1_1_0" tl="B1" linkIndex="1" dir="s" state="O"/>
    <connection from="B2B1" to="B1B0" fromLane="1" toLane="1" via=":B1_1_1" tl="B1" linkIndex="2" dir="s" state="O"/>
    <connection from="B2B1" to="B1C1" fromLane="1" toLane="1" via=":B1_3_0" tl="B1" linkIndex="3" dir="l" state="o"/>
    <connection from="B2B1" to="B1B2" fromLane="1" toLane="1" via=":B1_4_0" tl="B1" linkIndex="4" dir="t" state="o"/>
    <connection from="B2B3" to="B3C3" fromLane="0" toLane="0" via=":B3_10_0" tl="B3" linkIndex="10" dir="r" state="O"/>
    <connection from="B2B3" to="B3B4" fromLane="0" toLane="0" via=":B3_11_0" tl="B3" linkIndex="11" dir="s" state="O"/>
    <connection from="B2B3" to="B3B4" fromLane="1" toLane="1" via=":B3_11_1" tl="B3" linkIndex="12" dir="s" state="O"/>
    <connection from="B2B3" to="B3A3" fromLane="1" toLane="1" via=":B3_13_0" tl="B3" linkIndex="13" dir="l" state="o"/>
    <connection from="B2B3" to="B3B2" fromLane="1" toLane="1" via=":B3_14_0" tl="B3" linkIndex="14" dir="t" state="o"/>
    <connection from="B2C2" to="C2C1" fromLane="0" toLane="0" via=":C2_15_0" tl="C2" linkIndex="15" dir="r" state="o"/>
    <connection from="B2C2" to="C2D2" fromLane="0" toLane="0" via=":C2_16_0" tl="C2" linkIndex="16" dir="s" state="o"/>
    <connection from="B2C2" to="C2D2" fromLane="1" toLane="1" via=":C2_16_1" tl="C2" linkIndex="17" dir="s" state="o"/>
    <connection from="B2C2" to="C2C3" fromLane="1" toLane="1" via=":C2_18_0" tl="C2" linkIndex="18" dir="l" state="o"/>
    <connection from="B2C2" to="C2B2" fromLane="1" toLane="1" via=":C2_19_0" tl="C2" linkIndex="19" dir="t" state="o"/>
    <connection from="B3A3" to="A3A4" fromLane="0" toLane="0" via=":A3_5_0" tl="A3" linkIndex="5" dir="r" state="o"/>
    <connection from="B3A3" to="A3left3" fromLane="0" toLane="0" via=":A3_6_0" tl="A3" linkIndex="6" dir="s" state="o"/>
    <connection from="B3A3" to="A3left3" fromLane="1" toLane="1" via=":A3_6_1" tl="A3" linkIndex="7" dir="s" state="o"/>
    <connection from="B3A3" to="A3A2" fromLane="1" toLane="1" via=":A3_8_0" tl="A3" linkIndex="8" dir="l" state="o"/>
    <connection from="B3A3" to="A3B3" fromLane="1" toLane="1" via=":A3_9_0" tl="A3" linkIndex="9" dir="t" state="o"/>
    <connection from="B3B2" to="B2A2" fromLane="0" toLane="0" via=":B2_0_0" tl="B2" linkIndex="0" dir="r" state="O"/>
    <connection from="B3B2" to="B2B1" fromLane="0" toLane="0" via=":B2_1_0" tl="B2" linkIndex="1" dir="s" state="O"/>
    <connection from="B3B2" to="B2B1" fromLane="1" toLane="1" via=":B2_1_1" tl="B2" linkIndex="2" dir="s" state="O"/>
    <connection from="B3B2" to="B2C2" fromLane="1" toLane="1" via=":B2_3_0" tl="B2" linkIndex="3" dir="l" state="o"/>
    <connection from="B3B2" to="B2B3" fromLane="1" toLane="1" via=":B2_4_0" tl="B2" linkIndex="4" dir="t" state="o"/>
    <connection from="B3B4" to="B4C4" fromLane="0" toLane="0" via=":B4_10_0" tl="B4" linkIndex="10" dir="r" state="O"/>
    <connection from="B3B4" to="B4top1" fromLane="0" toLane="0" via=":B4_11_0" tl="B4" linkIndex="11" dir="s" state="O"/>
    <connection from="B3B4" to="B4top1" fromLane="1" toLane="1" via=":B4_11_1" tl="B4" linkIndex="12" dir="s" state="O"/>
    <connection from="B3B4" to="B4A4" fromLane="1" toLane="1" via=":B4_13_0" tl="B4" linkIndex="13" dir="l" state="o"/>
    <connection from="B3B4" to="B4B3" fromLane="1" toLane="1" via=":B4_14_0" tl="B4" linkIndex="14" dir="t" state="o"/>
    <connection from="B3C3" to="C3C2" fromLane="0" toLane="0" via=":C3_15_0" tl="C3" linkIndex="15" dir="r" state="o"/>
    <connection from="B3C3" to="C3D3" fromLane="0" toLane="0" via=":C3_16_0" tl="C3" linkIndex="16" dir="s" state="o"/>
    <connection from="B3C3" to="C3D3" fromLane="1" toLane="1" via=":C3_16_1" tl="C3" linkIndex="17" dir="s" state="o"/>
    <connection from="B3C3" to="C3C4" fromLane="1" toLane="1" via=":C3_18_0" tl="C3" linkIndex="18" dir="l" state="o"/>
    <connection from="B3C3" to="C3B3" fromLane="1" toLane="1" via=":C3_19_0" tl="C3" linkIndex="19" dir="t" state="o"/>
    <connection from="B4A4" to="A4top0" fromLane="0" toLane="0" via=":A4_5_0" tl="A4" linkIndex="5" dir="r" state="o"/>
    <connection from="B4A4" to="A4left4" fromLane="0" toLane="0" via=":A4_6_0" tl="A4" linkIndex="6" dir="s" state="o"/>
    <connection from="B4A4" to="A4left4" fromLane="1" toLane="1" via=":A4_6_1" tl="A4" linkIndex="7" dir="s" state="o"/>
    <connection from="B4A4" to="A4A3" fromLane="1" toLane="1" via=":A4_8_0" tl="A4" linkIndex="8" dir="l" state="o"/>
    <connection from="B4A4" to="A4B4" fromLane="1" toLane="1" via=":A4_9_0" tl="A4" linkIndex="9" dir="t" state="o"/>
    <connection from="B4B3" to="B3A3" fromLane="0" toLane="0" via=":B3_0_0" tl="B3" linkIndex="0" dir="r" state="O"/>
    <connection from="B4B3" to="B3B2" fromLane="0" toLane="0" via=":B3_1_0" tl="B3" linkIndex="1" dir="s" state="O"/>
    <connection from="B4B3" to="B3B2" fromLane="1" toLane="1" via=":B3_1_1" tl="B3" linkIndex="2" dir="s" state="O"/>
    <connection from="B4B3" to="B3C3" fromLane="1" toLane="1" via=":B3_3_0" tl="B3" linkIndex="3" dir="l" state="o"/>
    <connection from="B4B3" to="B3B4" fromLane="1" toLane="1" via=":B3_4_0" tl="B3" linkIndex="4" dir="t" state="o"/>
    <connection from="B4C4" to="C4C3" fromLane="0" toLane="0" via=":C4_15_0" tl="C4" linkIndex="15" dir="r" state="o"/>
    <connection from="B4C4" to="C4D4" fromLane="0" toLane="0" via=":C4_16_0" tl="C4" linkIndex="16" dir="s" state="o"/>
    <connection from="B4C4" to="C4D4" fromLane="1" toLane="1" via=":C4_16_1" tl="C4" linkIndex="17" dir="s" state="o"/>
    <connection from="B4C4" to="C4top2" fromLane="1" toLane="1" via=":C4_18_0" tl="C4" linkIndex="18" dir="l" state="o"/>
    <connection from="B4C4" to="C4B4" fromLane="1" toLane="1" via=":C4_19_0" tl="C4" linkIndex="19" dir="t" state="o"/>
    <connection from="B4top1" to="top1B4" fromLane="1" toLane="1" via=":top1_0_0" dir="t" state="M"/>
    <connection from="C0B0" to="B0B1" fromLane="0" toLane="0" via=":B0_5_0" tl="B0" linkIndex="5" dir="r" state="o"/>
    <connection from="C0B0" to="B0A0" fromLane="0" toLane="0" via=":B0_6_0" tl="B0" linkIndex="6" dir="s" state="o"/>
    <connection from="C0B0" to="B0A0" fromLane="1" toLane="1" via=":B0_6_1" tl="B0" linkIndex="7" dir="s" state="o"/>
    <connection from="C0B0" to="B0bottom1" fromLane="1" toLane="1" via=":B0_8_0" tl="B0" linkIndex="8" dir="l" state="o"/>
    <connection from="C0B0" to="B0C0" fromLane="1" toLane="1" via=":B0_9_0" tl="B0" linkIndex="9" dir="t" state="o"/>
    <connection from="C0C1" to="C1D1" fromLane="0" toLane="0" via=":C1_10_0" tl="C1" linkIndex="10" dir="r" state="O"/>
    <connection from="C0C1" to="C1C2" fromLane="0" toLane="0" via=":C1_11_0" tl="C1" linkIndex="11" dir="s" state="O"/>
    <connection from="C0C1" to="C1C2" fromLane="1" toLane="1" via=":C1_11_1" tl="C1" linkIndex="12" dir="s" state="O"/>
    <connection from="C0C1" to="C1B1" fromLane="1" toLane="1" via=":C1_13_0" tl="C1" linkIndex="13" dir="l" state="o"/>
    <connection from="C0C1" to="C1C0" fromLane="1" toLane="1" via=":C1_14_0" tl="C1" linkIndex="14" dir="t" state="o"/>
    <connection from="C0D0" to="D0bottom3" fromLane="0" toLane="0" via=":D0_15_0" tl="D0" linkIndex="15" dir="r" state="o"/>
    <connection from="C0D0" to="D0E0" fromLane="0" toLane="0" via=":D0_16_0" tl="D0" linkIndex="16" dir="s" state="o"/>
    <connection from="C0D0" to="D0E0" fromLane="1" toLane="1" via=":D0_16_1" tl="D0" linkIndex="17" dir="s" state="o"/>
    <connection from="C0D0" to="D0D1" fromLane="1" toLane="1" via=":D0_18_0" tl="D0" linkIndex="18" dir="l" state="o"/>
    <connection from="C0D0" to="D0C0" fromLane="1" toLane="1" via=":D0_19_0" tl="D0" linkIndex="19" dir="t" state="o"/>
    <connection from="C0bottom2" to="bottom2C0" fromLane="1" toLane="1" via=":bottom2_0_0" dir="t" state="M"/>
    <connection from="C1B1" to="B1B2" fromLane="0" toLane="0" via=":B1_5_0" tl="B1" linkIndex="5" dir="r" state="o"/>
    <connection from="C1B1" to="B1A1" fromLane="0" toLane="0" via=":B1_6_0" tl="B1" linkIndex="6" dir="s" state="o"/>
    <connection from="C1B1" to="B1A1" fromLane="1" toLane="1" via=":B1_6_1" tl="B1" linkIndex="7" dir="s" state="o"/>
    <connection from="C1B1" to="B1B0" fromLane="1" toLane="1" via=":B1_8_0" tl="B1" linkIndex="8" dir="l" state="o"/>
    <connection from="C1B1" to="B1C1" fromLane="1" toLane="1" via=":B1_9_0" tl="B1" linkIndex="9" dir="t" state="o"/>
    <connection from="C1C0" to="C0B0" fromLane="0" toLane="0" via=":C0_0_0" tl="C0" linkIndex="0" dir="r" state="O"/>
    <connection from="C1C0" to="C0bottom2" fromLane="0" toLane="0" via=":C0_1_0" tl="C0" linkIndex="1" dir="s" state="O"/>
    <connection from="C1C0" to="C0bottom2" fromLane="1" toLane="1" via=":C0_1_1" tl="C0" linkIndex="2" dir="s" state="O"/>
    <connection from="C1C0" to="C0D0" fromLane="1" toLane="1" via=":C0_3_0" tl="C0" linkIndex="3" dir="l" state="o"/>
    <connection from="C1C0" to="C0C1" fromLane="1" toLane="1" via=":C0_4_0" tl="C0" linkIndex="4" dir="t" state="o"/>
    <connection from="C1C2" to="C2D2" fromLane="0" toLane="0" via=":C2_10_0" tl="C2" linkIndex="10" dir="r" state="O"/>
    <connection from="C1C2" to="C2C3" fromLane="0" toLane="0" via=":C2_11_0" tl="C2" linkIndex="11" dir="s" state="O"/>
    <connection from="C1C2" to="C2C3" fromLane="1" toLane="1" via=":C2_11_1" tl="C2" linkIndex="12" dir="s" state="O"/>
    <connection from="C1C2" to="C2B2" fromLane="1" toLane="1" via=":C2_13_0" tl="C2" linkIndex="13" dir="l" state="o"/>
    <connection from="C1C2" to="C2C1" fromLane="1" toLane="1" via=":C2_14_0" tl="C2" linkIndex="14" dir="t" state="o"/>
    <connection from="C1D1" to="D1D0" fromLane="0" toLane="0" via=":D1_15_0" tl="D1" linkIndex="15" dir="r" state="o"/>
    <connection from="C1D1" to="D1E1" fromLane="0" toLane="0" via=":D1_16_0" tl="D1" linkIndex="16" dir="s" state="o"/>
    <connection from="C1D1" to="D1E1" fromLane="1" toLane="1" via=":D1_16_1" tl="D1" linkIndex="17" dir="s" state="o"/>
    <connection from="C1D1" to="D1D2" fromLane="1" toLane="1" via=":D1_18_0" tl="D1" linkIndex="18" dir="l" state="o"/>
    <connection from="C1D1" to="D1C1" fromLane="1" toLane="1" via=":D1_19_0" tl="D1" linkIndex="19" dir="t" state="o"/>
    <connection from="C2B2" to="B2B3" fromLane="0" toLane="0" via=":B2_5_0" tl="B2" linkIndex="5" dir="r" state="o"/>
    <connection from="C2B2" to="B2A2" fromLane="0" toLane="0" via=":B2_6_0" tl="B2" linkIndex="6" dir="s" state="o"/>
    <connection from="C2B2" to="B2A2" fromLane="1" toLane="1" via=":B2_6_1" tl="B2" linkIndex="7" dir="s" state="o"/>
    <connection from="C2B2" to="B2B1" fromLane="1" toLane="1" via=":B2_8_0" tl="B2" linkIndex="8" dir="l" state="o"/>
    <connection from="C2B2" to="B2C2" fromLane="1" toLane="1" via=":B2_9_0" tl="B2" linkIndex="9" dir="t" state="o"/>
    <connection from="C2C1" to="C1B1" fromLane="0" toLane="0" via=":C1_0_0" tl="C1" linkIndex="0" dir="r" state="O"/>
    <connection from="C2C1" to="C1C0" fromLane="0" toLane="0" via=":C1_1_0" tl="C1" linkIndex="1" dir="s" state="O"/>
    <connection from="C2C1" to="C1C0" fromLane="1" toLane="1" via=":C1_1_1" tl="C1" linkIndex="2" dir="s" state="O"/>
    <connection from="C2C1" to="C1D1" fromLane="1" toLane="1" via=":C1_3_0" tl="C1" linkIndex="3" dir="l" state="o"/>
    <connection from="C2C1" to="C1C2" fromLane="1" toLane="1" via=":C1_4_0" tl="C1" linkIndex="4" dir="t" state="o"/>
    <connection from="C2C3" to="C3D3" fromLane="0" toLane="0" via=":C3_10_0" tl="C3" linkIndex="10" dir="r" state="O"/>
    <connection from="C2C3" to="C3C4" fromLane="0" toLane="0" via=":C3_11_0" tl="C3" linkIndex="11" dir="s" state="O"/>
    <connection from="C2C3" to="C3C4" fromLane="1" toLane="1" via=":C3_11_1" tl="C3" linkIndex="12" dir="s" state="O"/>
    <connection from="C2C3" to="C3B3" fromLane="1" toLane="1" via=":C3_13_0" tl="C3" linkIndex="13" dir="l" state="o"/>
    <connection from="C2C3" to="C3C2" fromLane="1" toLane="1" via=":C3_14_0" tl="C3" linkIndex="14" dir="t" state="o"/>
    <connection from="C2D2" to="D2D1" fromLane="0" toLane="0" via=":D2_15_0" tl="D2" linkIndex="15" dir="r" state="o"/>
    <connection from="C2D2" to="D2E2" fromLane="0" toLane="0" via=":D2_16_0" tl="D2" linkIndex="16" dir="s" state="o"/>
    <connection from="C2D2" to="D2E2" fromLane="1" toLane="1" via=":D2_16_1" tl="D2" linkIndex="17" dir="s" state="o"/>
    <connection from="C2D2" to="D2D3" fromLane="1" toLane="1" via=":D2_18_0" tl="D2" linkIndex="18" dir="l" state="o"/>
    <connection from="C2D2" to="D2C2" fromLane="1" toLane="1" via=":D2_19_0" tl="D2" linkIndex="19" dir="t" state="o"/>
    <connection from="C3B3" to="B3B4" fromLane="0" toLane="0" via=":B3_5_0" tl="B3" linkIndex="5" dir="r" state="o"/>
    <connection from="C3B3" to="B3A3" fromLane="0" toLane="0" via=":B3_6_0" tl="B3" linkIndex="6" dir="s" state="o"/>
    <connection from="C3B3" to="B3A3" fromLane="1" toLane="1" via=":B3_6_1" tl="B3" linkIndex="7" dir="s" state="o"/>
    <connection from="C3B3" to="B3B2" fromLane="1" toLane="1" via=":B3_8_0" tl="B3" linkIndex="8" dir="l" state="o"/>
    <connection from="C3B3" to="B3C3" fromLane="1" toLane="1" via=":B3_9_0" tl="B3" linkIndex="9" dir="t" state="o"/>
    <connection from="C3C2" to="C2B2" fromLane="0" toLane="0" via=":C2_0_0" tl="C2" linkIndex="0" dir="r" state="O"/>
    <connection from="C3C2" to="C2C1" fromLane="0" toLane="0" via=":C2_1_0" tl="C2" linkIndex="1" dir="s" state="O"/>
    <connection from="C3C2" to="C2C1" fromLane="1" toLane="1" via=":C2_1_1" tl="C2" linkIndex="2" dir="s" state="O"/>
    <connection from="C3C2" to="C2D2" fromLane="1" toLane="1" via=":C2_3_0" tl="C2" linkIndex="3" dir="l" state="o"/>
    <connection from="C3C2" to="C2C3" fromLane="1" toLane="1" via=":C2_4_0" tl="C2" linkIndex="4" dir="t" state="o"/>
    <connection from="C3C4" to="C4D4" fromLane="0" toLane="0" via=":C4_10_0" tl="C4" linkIndex="10" dir="r" state="O"/>
    <connection from="C3C4" to="C4top2" fromLane="0" toLane="0" via=":C4_11_0" tl="C4" linkIndex="11" dir="s" state="O"/>
    <connection from="C3C4" to="C4top2" fromLane="1" toLane="1" via=":C4_11_1" tl="C4" linkIndex="12" dir="s" state="O"/>
    <connection from="C3C4" to="C4B4" fromLane="1" toLane="1" via=":C4_13_0" tl="C4" linkIndex="13" dir="l" state="o"/>
    <connection from="C3C4" to="C4C3" fromLane="1" toLane="1" via=":C4_14_0" tl="C4" linkIndex="14" dir="t" state="o"/>
    <connection from="C3D3" to="D3D2" fromLane="0" toLane="0" via=":D3_15_0" tl="D3" linkIndex="15" dir="r" state="o"/>
    <connection from="C3D3" to="D3E3" fromLane="0" toLane="0" via=":D3_16_0" tl="D3" linkIndex="16" dir="s" state="o"/>
    <connection from="C3D3" to="D3E3" fromLane="1" toLane="1" via=":D3_16_1" tl="D3" linkIndex="17" dir="s" state="o"/>
    <connection from="C3D3" to="D3D4" fromLane="1" toLane="1" via=":D3_18_0" tl="D3" linkIndex="18" dir="l" state="o"/>
    <connection from="C3D3" to="D3C3" fromLane="1" toLane="1" via=":D3_19_0" tl="D3" linkIndex="19" dir="t" state="o"/>
    <connection from="C4B4" to="B4top1" fromLane="0" toLane="0" via=":B4_5_0" tl="B4" linkIndex="5" dir="r" state="o"/>
    <connection from="C4B4" to="B4A4" fromLane="0" toLane="0" via=":B4_6_0" tl="B4" linkIndex="6" dir="s" state="o"/>
    <connection from="C4B4" to="B4A4" fromLane="1" toLane="1" via=":B4_6_1" tl="B4" linkIndex="7" dir="s" state="o"/>
    <connection from="C4B4" to="B4B3" fromLane="1" toLane="1" via=":B4_8_0" tl="B4" linkIndex="8" dir="l" state="o"/>
    <connection from="C4B4" to="B4C4" fromLane="1" toLane="1" via=":B4_9_0" tl="B4" linkIndex="9" dir="t" state="o"/>
    <connection from="C4C3" to="C3B3" fromLane="0" toLane="0" via=":C3_0_0" tl="C3" linkIndex="0" dir="r" state="O"/>
    <connection from="C4C3" to="C3C2" fromLane="0" toLane="0" via=":C3_1_0" tl="C3" linkIndex="1" dir="s" state="O"/>
    <connection from="C4C3" to="C3C2" fromLane="1" toLane="1" via=":C3_1_1" tl="C3" linkIndex="2" dir="s" state="O"/>
    <connection from="C4C3" to="C3D3" fromLane="1" toLane="1" via=":C3_3_0" tl="C3" linkIndex="3" dir="l" state="o"/>
    <connection from="C4C3" to="C3C4" fromLane="1" toLane="1" via=":C3_4_0" tl="C3" linkIndex="4" dir="t" state="o"/>
    <connection from="C4D4" to="D4D3" fromLane="0" toLane="0" via=":D4_15_0" tl="D4" linkIndex="15" dir="r" state="o"/>
    <connection from="C4D4" to="D4E4" fromLane="0" toLane="0" via=":D4_16_0" tl="D4" linkIndex="16" dir="s" state="o"/>
    <connection from="C4D4" to="D4E4" fromLane="1" toLane="1" via=":D4_16_1" tl="D4" linkIndex="17" dir="s" state="o"/>
    <connection from="C4D4" to="D4top3" fromLane="1" toLane="1" via=":D4_18_0" tl="D4" linkIndex="18" dir="l" state="o"/>
    <connection from="C4D4" to="D4C4" fromLane="1" toLane="1" via=":D4_19_0" tl="D4" linkIndex="19" dir="t" state="o"/>
    <connection from="C4top2" to="top2C4" fromLane="1" toLane="1" via=":top2_0_0" dir="t" state="M"/>
    <connection from="D0C0" to="C0C1" fromLane="0" toLane="0" via=":C0_5_0" tl="C0" linkIndex="5" dir="r" state="o"/>
    <connection from="D0C0" to="C0B0" fromLane="0" toLane="0" via=":C0_6_0" tl="C0" linkIndex="6" dir="s" state="o"/>
    <connection from="D0C0" to="C0B0" fromLane="1" toLane="1" via=":C0_6_1" tl="C0" linkIndex="7" dir="s" state="o"/>
    <connection from="D0C0" to="C0bottom2" fromLane="1" toLane="1" via=":C0_8_0" tl="C0" linkIndex="8" dir="l" state="o"/>
    <connection from="D0C0" to="C0D0" fromLane="1" toLane="1" via=":C0_9_0" tl="C0" linkIndex="9" dir="t" state="o"/>
    <connection from="D0D1" to="D1E1" fromLane="0" toLane="0" via=":D1_10_0" tl="D1" linkIndex="10" dir="r" state="O"/>
    <connection from="D0D1" to="D1D2" fromLane="0" toLane="0" via=":D1_11_0" tl="D1" linkIndex="11" dir="s" state="O"/>
    <connection from="D0D1" to="D1D2" fromLane="1" toLane="1" via=":D1_11_1" tl="D1" linkIndex="12" dir="s" state="O"/>
    <connection from="D0D1" to="D1C1" fromLane="1" toLane="1" via=":D1_13_0" tl="D1" linkIndex="13" dir="l" state="o"/>
    <connection from="D0D1" to="D1D0" fromLane="1" toLane="1" via=":D1_14_0" tl="D1" linkIndex="14" dir="t" state="o"/>
    <connection from="D0E0" to="E0bottom4" fromLane="0" toLane="0" via=":E0_15_0" tl="E0" linkIndex="15" dir="r" state="o"/>
    <connection from="D0E0" to="E0right0" fromLane="0" toLane="0" via=":E0_16_0" tl="E0" linkIndex="16" dir="s" state="o"/>
    <connection from="D0E0" to="E0right0" fromLane="1" toLane="1" via=":E0_16_1" tl="E0" linkIndex="17" dir="s" state="o"/>
    <connection from="D0E0" to="E0E1" fromLane="1" toLane="1" via=":E0_18_0" tl="E0" linkIndex="18" dir="l" state="o"/>
    <connection from="D0E0" to="E0D0" fromLane="1" toLane="1" via=":E0_19_0" tl="E0" linkIndex="19" dir="t" state="o"/>
    <connection from="D0bottom3" to="bottom3D0" fromLane="1" toLane="1" via=":bottom3_0_0" dir="t" state="M"/>
    <connection from="D1C1" to="C1C2" fromLane="0" toLane="0" via=":C1_5_0" tl="C1" linkIndex="5" dir="r" state="o"/>
    <connection from="D1C1" to="C1B1" fromLane="0" toLane="0" via=":C1_6_0" tl="C1" linkIndex="6" dir="s" state="o"/>
    <connection from="D1C1" to="C1B1" fromLane="1" toLane="1" via=":C1_6_1" tl="C1" linkIndex="7" dir="s" state="o"/>
    <connection from="D1C1" to="C1C0" fromLane="1" toLane="1" via=":C1_8_0" tl="C1" linkIndex="8" dir="l" state="o"/>
    <connection from="D1C1" to="C1D1" fromLane="1" toLane="1" via=":C1_9_0" tl="C1" linkIndex="9" dir="t" state="o"/>
    <connection from="D1D0" to="D0C0" fromLane="0" toLane="0" via=":D0_0_0" tl="D0" linkIndex="0" dir="r" state="O"/>
    <connection from="D1D0" to="D0bottom3" fromLane="0" toLane="0" via=":D0_1_0" tl="D0" linkIndex="1" dir="s" state="O"/>
    <connection from="D1D0" to="D0bottom3" fromLane="1" toLane="1" via=":D0_1_1" tl="D0" linkIndex="2" dir="s" state="O"/>
    <connection from="D1D0" to="D0E0" fromLane="1" toLane="1" via=":D0_3_0" tl="D0" linkIndex="3" dir="l" state="o"/>
    <connection from="D1D0" to="D0D1" fromLane="1" toLane="1" via=":D0_4_0" tl="D0" linkIndex="4" dir="t" state="o"/>
    <connection from="D1D2" to="D2E2" fromLane="0" toLane="0" via=":D2_10_0" tl="D2" linkIndex="10" dir="r" state="O"/>
    <connection from="D1D2" to="D2D3" fromLane="0" toLane="0" via=":D2_11_0" tl="D2" linkIndex="11" dir="s" state="O"/>
    <connection from="D1D2" to="D2D3" fromLane="1" toLane="1" via=":D2_11_1" tl="D2" linkIndex="12" dir="s" state="O"/>
    <connection from="D1D2" to="D2C2" fromLane="1" toLane="1" via=":D2_13_0" tl="D2" linkIndex="13" dir="l" state="o"/>
    <connection from="D1D2" to="D2D1" fromLane="1" toLane="1" via=":D2_14_0" tl="D2" linkIndex="14" dir="t" state="o"/>
    <connection from="D1E1" to="E1E0" fromLane="0" toLane="0" via=":E1_15_0" tl="E1" linkIndex="15" dir="r" state="o"/>
    <connection from="D1E1" to="E1right1" fromLane="0" toLane="0" via=":E1_16_0" tl="E1" linkIndex="16" dir="s" state="o"/>
    <connection from="D1E1" to="E1right1" fromLane="1" toLane="1" via=":E1_16_1" tl="E1" linkIndex="17" dir="s" state="o"/>
    <connection from="D1E1" to="E1E2" fromLane="1" toLane="1" via=":E1_18_0" tl="E1" linkIndex="18" dir="l" state="o"/>
    <connection from="D1E1" to="E1D1" fromLane="1" toLane="1" via=":E1_19_0" tl="E1" linkIndex="19" dir="t" state="o"/>
    <connection from="D2C2" to="C2C3" fromLane="0" toLane="0" via=":C2_5_0" tl="C2" linkIndex="5" dir="r" state="o"/>
    <connection from="D2C2" to="C2B2" fromLane="0" toLane="0" via=":C2_6_0" tl="C2" linkIndex="6" dir="s" state="o"/>
    <connection from="D2C2" to="C2B2" fromLane="1" toLane="1" via=":C2_6_1" tl="C2" linkIndex="7" dir="s" state="o"/>
    <connection from="D2C2" to="C2C1" fromLane="1" toLane="1" via=":C2_8_0" tl="C2" linkIndex="8" dir="l" state="o"/>
    <connection from="D2C2" to="C2D2" fromLane="1" toLane="1" via=":C2_9_0" tl="C2" linkIndex="9" dir="t" state="o"/>
    <connection from="D2D1" to="D1C1" fromLane="0" toLane="0" via=":D1_0_0" tl="D1" linkIndex="0" dir="r" state="O"/>
    <connection from="D2D1" to="D1D0" fromLane="0" toLane="0" via=":D1_1_0" tl="D1" linkIndex="1" dir="s" state="O"/>
    <connection from="D2D1" to="D1D0" fromLane="1" toLane="1" via=":D1_1_1" tl="D1" linkIndex="2" dir="s" state="O"/>
    <connection from="D2D1" to="D1E1" fromLane="1" toLane="1" via=":D1_3_0" tl="D1" linkIndex="3" dir="l" state="o"/>
    <connection from="D2D1" to="D1D2" fromLane="1" toLane="1" via=":D1_4_0" tl="D1" linkIndex="4" dir="t" state="o"/>
    <connection from="D2D3" to="D3E3" fromLane="0" toLane="0" via=":D3_10_0" tl="D3" linkIndex="10" dir="r" state="O"/>
    <connection from="D2D3" to="D3D4" fromLane="0" toLane="0" via=":D3_11_0" tl="D3" linkIndex="11" dir="s" state="O"/>
    <connection from="D2D3" to="D3D4" fromLane="1" toLane="1" via=":D3_11_1" tl="D3" linkIndex="12" dir="s" state="O"/>
    <connection from="D2D3" to="D3C3" fromLane="1" toLane="1" via=":D3_13_0" tl="D3" linkIndex="13" dir="l" state="o"/>
    <connection from="D2D3" to="D3D2" fromLane="1" toLane="1" via=":D3_14_0" tl="D3" linkIndex="14" dir="t" state="o"/>
    <connection from="D2E2" to="E2E1" fromLane="0" toLane="0" via=":E2_15_0" tl="E2" linkIndex="15" dir="r" state="o"/>
    <connection from="D2E2" to="E2right2" fromLane="0" toLane="0" via=":E2_16_0" tl="E2" linkIndex="16" dir="s" state="o"/>
    <connection from="D2E2" to="E2right2" fromLane="1" toLane="1" via=":E2_16_1" tl="E2" linkIndex="17" dir="s" state="o"/>
    <connection from="D2E2" to="E2E3" fromLane="1" toLane="1" via=":E2_18_0" tl="E2" linkIndex="18" dir="l" state="o"/>
    <connection from="D2E2" to="E2D2" fromLane="1" toLane="1" via=":E2_19_0" tl="E2" linkIndex="19" dir="t" state="o"/>
    <connection from="D3C3" to="C3C4" fromLane="0" toLane="0" via=":C3_5_0" tl="C3" linkIndex="5" dir="r" state="o"/>
    <connection from="D3C3" to="C3B3" fromLane="0" toLane="0" via=":C3_6_0" tl="C3" linkIndex="6" dir="s" state="o"/>
    <connection from="D3C3" to="C3B3" fromLane="1" toLane="1" via=":C3_6_1" tl="C3" linkIndex="7" dir="s" state="o"/>
    <connection from="D3C3" to="C3C2" fromLane="1" toLane="1" via=":C3_8_0" tl="C3" linkIndex="8" dir="l" state="o"/>
    <connection from="D3C3" to="C3D3" fromLane="1" toLane="1" via=":C3_9_0" tl="C3" linkIndex="9" dir="t" state="o"/>
    <connection from="D3D2" to="D2C2" fromLane="0" toLane="0" via=":D2_0_0" tl="D2" linkIndex="0" dir="r" state="O"/>
    <connection from="D3D2" to="D2D1" fromLane="0" toLane="0" via=":D2_1_0" tl="D2" linkIndex="1" dir="s" state="O"/>
    <connection from="D3D2" to="D2D1" fromLane="1" toLane="1" via=":D2_1_1" tl="D2" linkIndex="2" dir="s" state="O"/>
    <connection from="D3D2" to="D2E2" fromLane="1" toLane="1" via=":D2_3_0" tl="D2" linkIndex="3" dir="l" state="o"/>
    <connection from="D3D2" to="D2D3" fromLane="1" toLane="1" via=":D2_4_0" tl="D2" linkIndex="4" dir="t" state="o"/>
    <connection from="D3D4" to="D4E4" fromLane="0" toLane="0" via=":D4_10_0" tl="D4" linkIndex="10" dir="r" state="O"/>
    <connection from="D3D4" to="D4top3" fromLane="0" toLane="0" via=":D4_11_0" tl="D4" linkIndex="11" dir="s" state="O"/>
    <connection from="D3D4" to="D4top3" fromLane="1" toLane="1" via=":D4_11_1" tl="D4" linkIndex="12" dir="s" state="O"/>
    <connection from="D3D4" to="D4C4" fromLane="1" toLane="1" via=":D4_13_0" tl="D4" linkIndex="13" dir="l" state="o"/>
    <connection from="D3D4" to="D4D3" fromLane="1" toLane="1" via=":D4_14_0" tl="D4" linkIndex="14" dir="t" state="o"/>
    <connection from="D3E3" to="E3E2" fromLane="0" toLane="0" via=":E3_15_0" tl="E3" linkIndex="15" dir="r" state="o"/>
    <connection from="D3E3" to="E3right3" fromLane="0" toLane="0" via=":E3_16_0" tl="E3" linkIndex="16" dir="s" state="o"/>
    <connection from="D3E3" to="E3right3" fromLane="1" toLane="1" via=":E3_16_1" tl="E3" linkIndex="17" dir="s" state="o"/>
    <connection from="D3E3" to="E3E4" fromLane="1" toLane="1" via=":E3_18_0" tl="E3" linkIndex="18" dir="l" state="o"/>
    <connection from="D3E3" to="E3D3" fromLane="1" toLane="1" via=":E3_19_0" tl="E3" linkIndex="19" dir="t" state="o"/>
    <connection from="D4C4" to="C4top2" fromLane="0" toLane="0" via=":C4_5_0" tl="C4" linkIndex="5" dir="r" state="o"/>
    <connection from="D4C4" to="C4B4" fromLane="0" toLane="0" via=":C4_6_0" tl="C4" linkIndex="6" dir="s" state="o"/>
    <connection from="D4C4" to="C4B4" fromLane="1" toLane="1" via=":C4_6_1" tl="C4" linkIndex="7" dir="s" state="o"/>
    <connection from="D4C4" to="C4C3" fromLane="1" toLane="1" via=":C4_8_0" tl="C4" linkIndex="8" dir="l" state="o"/>
    <connection from="D4C4" to="C4D4" fromLane="1" toLane="1" via=":C4_9_0" tl="C4" linkIndex="9" dir="t" state="o"/>
    <connection from="D4D3" to="D3C3" fromLane="0" toLane="0" via=":D3_0_0" tl="D3" linkIndex="0" dir="r" state="O"/>
    <connection from="D4D3" to="D3D2" fromLane="0" toLane="0" via=":D3_1_0" tl="D3" linkIndex="1" dir="s" state="O"/>
    <connection from="D4D3" to="D3D2" fromLane="1" toLane="1" via=":D3_1_1" tl="D3" linkIndex="2" dir="s" state="O"/>
    <connection from="D4D3" to="D3E3" fromLane="1" toLane="1" via=":D3_3_0" tl="D3" linkIndex="3" dir="l" state="o"/>
    <connection from="D4D3" to="D3D4" fromLane="1" toLane="1" via=":D3_4_0" tl="D3" linkIndex="4" dir="t" state="o"/>
    <connection from="D4E4" to="E4E3" fromLane="0" toLane="0" via=":E4_15_0" tl="E4" linkIndex="15" dir="r" state="o"/>
    <connection from="D4E4" to="E4right4" fromLane="0" toLane="0" via=":E4_16_0" tl="E4" linkIndex="16" dir="s" state="o"/>
    <connection from="D4E4" to="E4right4" fromLane="1" toLane="1" via=":E4_16_1" tl="E4" linkIndex="17" dir="s" state="o"/>
    <connection from="D4E4" to="E4top4" fromLane="1" toLane="1" via=":E4_18_0" tl="E4" linkIndex="18" dir="l" state="o"/>
    <connection from="D4E4" to="E4D4" fromLane="1" toLane="1" via=":E4_19_0" tl="E4" linkIndex="19" dir="t" state="o"/>
    <connection from="D4top3" to="top3D4" fromLane="1" toLane="1" via=":top3_0_0" dir="t" state="M"/>
    <connection from="E0D0" to="D0D1" fromLane="0" toLane="0" via=":D0_5_0" tl="D0" linkIndex="5" dir="r" state="o"/>
    <connection from="E0D0" to="D0C0" fromLane="0" toLane="0" via=":D0_6_0" tl="D0" linkIndex="6" dir="s" state="o"/>
    <connection from="E0D0" to="D0C0" fromLane="1" toLane="1" via=":D0_6_1" tl="D0" linkIndex="7" dir="s" state="o"/>
    <connection from="E0D0" to="D0bottom3" fromLane="1" toLane="1" via=":D0_8_0" tl="D0" linkIndex="8" dir="l" state="o"/>
    <connection from="E0D0" to="D0E0" fromLane="1" toLane="1" via=":D0_9_0" tl="D0" linkIndex="9" dir="t" state="o"/>
    <connection from="E0E1" to="E1right1" fromLane="0" toLane="0" via=":E1_10_0" tl="E1" linkIndex="10" dir="r" state="O"/>
    <connection from="E0E1" to="E1E2" fromLane="0" toLane="0" via=":E1_11_0" tl="E1" linkIndex="11" dir="s" state="O"/>
    <connection from="E0E1" to="E1E2" fromLane="1" toLane="1" via=":E1_11_1" tl="E1" linkIndex="12" dir="s" state="O"/>
    <connection from="E0E1" to="E1D1" fromLane="1" toLane="1" via=":E1_13_0" tl="E1" linkIndex="13" dir="l" state="o"/>
    <connection from="E0E1" to="E1E0" fromLane="1" toLane="1" via=":E1_14_0" tl="E1" linkIndex="14" dir="t" state="o"/>
    <connection from="E0bottom4" to="bottom4E0" fromLane="1" toLane="1" via=":bottom4_0_0" dir="t" state="M"/>
    <connection from="E0right0" to="right0E0" fromLane="1" toLane="1" via=":right0_0_0" dir="t" state="M"/>
    <connection from="E1D1" to="D1D2" fromLane="0" toLane="0" via=":D1_5_0" tl="D1" linkIndex="5" dir="r" state="o"/>
    <connection from="E1D1" to="D1C1" fromLane="0" toLane="0" via=":D1_6_0" tl="D1" linkIndex="6" dir="s" state="o"/>
    <connection from="E1D1" to="D1C1" fromLane="1" toLane="1" via=":D1_6_1" tl="D1" linkIndex="7" dir="s" state="o"/>
    <connection from="E1D1" to="D1D0" fromLane="1" toLane="1" via=":D1_8_0" tl="D1" linkIndex="8" dir="l" state="o"/>
    <connection from="E1D1" to="D1E1" fromLane="1" toLane="1" via=":D1_9_0" tl="D1" linkIndex="9" dir="t" state="o"/>
    <connection from="E1E0" to="E0D0" fromLane="0" toLane="0" via=":E0_0_0" tl="E0" linkIndex="0" dir="r" state="O"/>
    <connection from="E1E0" to="E0bottom4" fromLane="0" toLane="0" via=":E0_1_0" tl="E0" linkIndex="1" dir="s" state="O"/>
    <connection from="E1E0" to="E0bottom4" fromLane="1" toLane="1" via=":E0_1_1" tl="E0" linkIndex="2" dir="s" state="O"/>
    <connection from="E1E0" to="E0right0" fromLane="1" toLane="1" via=":E0_3_0" tl="E0" linkIndex="3" dir="l" state="o"/>
    <connection from="E1E0" to="E0E1" fromLane="1" toLane="1" via=":E0_4_0" tl="E0" linkIndex="4" dir="t" state="o"/>
    <connection from="E1E2" to="E2right2" fromLane="0" toLane="0" via=":E2_10_0" tl="E2" linkIndex="10" dir="r" state="O"/>
    <connection from="E1E2" to="E2E3" fromLane="0" toLane="0" via=":E2_11_0" tl="E2" linkIndex="11" dir="s" state="O"/>
    <connection from="E1E2" to="E2E3" fromLane="1" toLane="1" via=":E2_11_1" tl="E2" linkIndex="12" dir="s" state="O"/>
    <connection from="E1E2" to="E2D2" fromLane="1" toLane="1" via=":E2_13_0" tl="E2" linkIndex="13" dir="l" state="o"/>
    <connection from="E1E2" to="E2E1" fromLane="1" toLane="1" via=":E2_14_0" tl="E2" linkIndex="14" dir="t" state="o"/>
    <connection from="E1right1" to="right1E1" fromLane="1" toLane="1" via=":right1_0_0" dir="t" state="M"/>
    <connection from="E2D2" to="D2D3" fromLane="0" toLane="0" via=":D2_5_0" tl="D2" linkIndex="5" dir="r" state="o"/>
    <connection from="E2D2" to="D2C2" fromLane="0" toLane="0" via=":D2_6_0" tl="D2" linkIndex="6" dir="s" state="o"/>
    <connection from="E2D2" to="D2C2" fromLane="1" toLane="1" via=":D2_6_1" tl="D2" linkIndex="7" dir="s" state="o"/>
    <connection from="E2D2" to="D2D1" fromLane="1" toLane="1" via=":D2_8_0" tl="D2" linkIndex="8" dir="l" state="o"/>
    <connection from="E2D2" to="D2E2" fromLane="1" toLane="1" via=":D2_9_0" tl="D2" linkIndex="9" dir="t" state="o"/>
    <connection from="E2E1" to="E1D1" fromLane="0" toLane="0" via=":E1_0_0" tl="E1" linkIndex="0" dir="r" state="O"/>
    <connection from="E2E1" to="E1E0" fromLane="0" toLane="0" via=":E1_1_0" tl="E1" linkIndex="1" dir="s" state="O"/>
    <connection from="E2E1" to="E1E0" fromLane="1" toLane="1" via=":E1_1_1" tl="E1" linkIndex="2" dir="s" state="O"/>
    <connection from="E2E1" to="E1right1" fromLane="1" toLane="1" via=":E1_3_0" tl="E1" linkIndex="3" dir="l" state="o"/>
    <connection from="E2E1" to="E1E2" fromLane="1" toLane="1" via=":E1_4_0" tl="E1" linkIndex="4" dir="t" state="o"/>
    <connection from="E2E3" to="E3right3" fromLane="0" toLane="0" via=":E3_10_0" tl="E3" linkIndex="10" dir="r" state="O"/>
    <connection from="E2E3" to="E3E4" fromLane="0" toLane="0" via=":E3_11_0" tl="E3" linkIndex="11" dir="s" state="O"/>
    <connection from="E2E3" to="E3E4" fromLane="1" toLane="1" via=":E3_11_1" tl="E3" linkIndex="12" dir="s" state="O"/>
    <connection from="E2E3" to="E3D3" fromLane="1" toLane="1" via=":E3_13_0" tl="E3" linkIndex="13" dir="l" state="o"/>
    <connection from="E2E3" to="E3E2" fromLane="1" toLane="1" via=":E3_14_0" tl="E3" linkIndex="14" dir="t" state="o"/>
    <connection from="E2right2" to="right2E2" fromLane="1" toLane="1" via=":right2_0_0" dir="t" state="M"/>
    <connection from="E3D3" to="D3D4" fromLane="0" toLane="0" via=":D3_5_0" tl="D3" linkIndex="5" dir="r" state="o"/>
    <connection from="E3D3" to="D3C3" fromLane="0" toLane="0" via=":D3_6_0" tl="D3" linkIndex="6" dir="s" state="o"/>
    <connection from="E3D3" to="D3C3" fromLane="1" toLane="1" via=":D3_6_1" tl="D3" linkIndex="7" dir="s" state="o"/>
    <connection from="E3D3" to="D3D2" fromLane="1" toLane="1" via=":D3_8_0" tl="D3" linkIndex="8" dir="l" state="o"/>
    <connection from="E3D3" to="D3E3" fromLane="1" toLane="1" via=":D3_9_0" tl="D3" linkIndex="9" dir="t" state="o"/>
    <connection from="E3E2" to="E2D2" fromLane="0" toLane="0" via=":E2_0_0" tl="E2" linkIndex="0" dir="r" state="O"/>
    <connection from="E3E2" to="E2E1" fromLane="0" toLane="0" via=":E2_1_0" tl="E2" linkIndex="1" dir="s" state="O"/>
    <connection from="E3E2" to="E2E1" fromLane="1" toLane="1" via=":E2_1_1" tl="E2" linkIndex="2" dir="s" state="O"/>
    <connection from="E3E2" to="E2right2" fromLane="1" toLane="1" via=":E2_3_0" tl="E2" linkIndex="3" dir="l" state="o"/>
    <connection from="E3E2" to="E2E3" fromLane="1" toLane="1" via=":E2_4_0" tl="E2" linkIndex="4" dir="t" state="o"/>
    <connection from="E3E4" to="E4right4" fromLane="0" toLane="0" via=":E4_10_0" tl="E4" linkIndex="10" dir="r" state="O"/>
    <connection from="E3E4" to="E4top4" fromLane="0" toLane="0" via=":E4_11_0" tl="E4" linkIndex="11" dir="s" state="O"/>
    <connection from="E3E4" to="E4top4" fromLane="1" toLane="1" via=":E4_11_1" tl="E4" linkIndex="12" dir="s" state="O"/>
    <connection from="E3E4" to="E4D4" fromLane="1" toLane="1" via=":E4_13_0" tl="E4" linkIndex="13" dir="l" state="o"/>
    <connection from="E3E4" to="E4E3" fromLane="1" toLane="1" via=":E4_14_0" tl="E4" linkIndex="14" dir="t" state="o"/>
    <connection from="E3right3" to="right3E3" fromLane="1" toLane="1" via=":right3_0_0" dir="t" state="M"/>
    <connection from="E4D4" to="D4top3" fromLane="0" toLane="0" via=":D4_5_0" tl="D4" linkIndex="5" dir="r" state="o"/>
    <connection from="E4D4" to="D4C4" fromLane="0" toLane="0" via=":D4_6_0" tl="D4" linkIndex="6" dir="s" state="o"/>
    <connection from="E4D4" to="D4C4" fromLane="1" toLane="1" via=":D4_6_1" tl="D4" linkIndex="7" dir="s" state="o"/>
    <connection from="E4D4" to="D4D3" fromLane="1" toLane="1" via=":D4_8_0" tl="D4" linkIndex="8" dir="l" state="o"/>
    <connection from="E4D4" to="D4E4" fromLane="1" toLane="1" via=":D4_9_0" tl="D4" linkIndex="9" dir="t" state="o"/>
    <connection from="E4E3" to="E3D3" fromLane="0" toLane="0" via=":E3_0_0" tl="E3" linkIndex="0" dir="r" state="O"/>
    <connection from="E4E3" to="E3E2" fromLane="0" toLane="0" via=":E3_1_0" tl="E3" linkIndex="1" dir="s" state="O"/>
    <connection from="E4E3" to="E3E2" fromLane="1" toLane="1" via=":E3_1_1" tl="E3" linkIndex="2" dir="s" state="O"/>
    <connection from="E4E3" to="E3right3" fromLane="1" toLane="1" via=":E3_3_0" tl="E3" linkIndex="3" dir="l" state="o"/>
    <connection from="E4E3" to="E3E4" fromLane="1" toLane="1" via=":E3_4_0" tl="E3" linkIndex="4" dir="t" state="o"/>
    <connection from="E4right4" to="right4E4" fromLane="1" toLane="1" via=":right4_0_0" dir="t" state="M"/>
    <connection from="E4top4" to="top4E4" fromLane="1" toLane="1" via=":top4_0_0" dir="t" state="M"/>
    <connection from="bottom0A0" to="A0B0" fromLane="0" toLane="0" via=":A0_10_0" tl="A0" linkIndex="10" dir="r" state="O"/>
    <connection from="bottom0A0" to="A0A1" fromLane="0" toLane="0" via=":A0_11_0" tl="A0" linkIndex="11" dir="s" state="O"/>
    <connection from="bottom0A0" to="A0A1" fromLane="1" toLane="1" via=":A0_11_1" tl="A0" linkIndex="12" dir="s" state="O"/>
    <connection from="bottom0A0" to="A0left0" fromLane="1" toLane="1" via=":A0_13_0" tl="A0" linkIndex="13" dir="l" state="o"/>
    <connection from="bottom0A0" to="A0bottom0" fromLane="1" toLane="1" via=":A0_14_0" tl="A0" linkIndex="14" dir="t" state="o"/>
    <connection from="bottom1B0" to="B0C0" fromLane="0" toLane="0" via=":B0_10_0" tl="B0" linkIndex="10" dir="r" state="O"/>
    <connection from="bottom1B0" to="B0B1" fromLane="0" toLane="0" via=":B0_11_0" tl="B0" linkIndex="11" dir="s" state="O"/>
    <connection from="bottom1B0" to="B0B1" fromLane="1" toLane="1" via=":B0_11_1" tl="B0" linkIndex="12" dir="s" state="O"/>
    <connection from="bottom1B0" to="B0A0" fromLane="1" toLane="1" via=":B0_13_0" tl="B0" linkIndex="13" dir="l" state="o"/>
    <connection from="bottom1B0" to="B0bottom1" fromLane="1" toLane="1" via=":B0_14_0" tl="B0" linkIndex="14" dir="t" state="o"/>
    <connection from="bottom2C0" to="C0D0" fromLane="0" toLane="0" via=":C0_10_0" tl="C0" linkIndex="10" dir="r" state="O"/>
    <connection from="bottom2C0" to="C0C1" fromLane="0" toLane="0" via=":C0_11_0" tl="C0" linkIndex="11" dir="s" state="O"/>
    <connection from="bottom2C0" to="C0C1" fromLane="1" toLane="1" via=":C0_11_1" tl="C0" linkIndex="12" dir="s" state="O"/>
    <connection from="bottom2C0" to="C0B0" fromLane="1" toLane="1" via=":C0_13_0" tl="C0" linkIndex="13" dir="l" state="o"/>
    <connection from="bottom2C0" to="C0bottom2" fromLane="1" toLane="1" via=":C0_14_0" tl="C0" linkIndex="14" dir="t" state="o"/>
    <connection from="bottom3D0" to="D0E0" fromLane="0" toLane="0" via=":D0_10_0" tl="D0" linkIndex="10" dir="r" state="O"/>
    <connection from="bottom3D0" to="D0D1" fromLane="0" toLane="0" via=":D0_11_0" tl="D0" linkIndex="11" dir="s" state="O"/>
    <connection from="bottom3D0" to="D0D1" fromLane="1" toLane="1" via=":D0_11_1" tl="D0" linkIndex="12" dir="s" state="O"/>
    <connection from="bottom3D0" to="D0C0" fromLane="1" toLane="1" via=":D0_13_0" tl="D0" linkIndex="13" dir="l" state="o"/>
    <connection from="bottom3D0" to="D0bottom3" fromLane="1" toLane="1" via=":D0_14_0" tl="D0" linkIndex="14" dir="t" state="o"/>
    <connection from="bottom4E0" to="E0right0" fromLane="0" toLane="0" via=":E0_10_0" tl="E0" linkIndex="10" dir="r" state="O"/>
    <connection from="bottom4E0" to="E0E1" fromLane="0" toLane="0" via=":E0_11_0" tl="E0" linkIndex="11" dir="s" state="O"/>
    <connection from="bottom4E0" to="E0E1" fromLane="1" toLane="1" via=":E0_11_1" tl="E0" linkIndex="12" dir="s" state="O"/>
    <connection from="bottom4E0" to="E0D0" fromLane="1" toLane="1" via=":E0_13_0" tl="E0" linkIndex="13" dir="l" state="o"/>
    <connection from="bottom4E0" to="E0bottom4" fromLane="1" toLane="1" via=":E0_14_0" tl="E0" linkIndex="14" dir="t" state="o"/>
    <connection from="left0A0" to="A0bottom0" fromLane="0" toLane="0" via=":A0_15_0" tl="A0" linkIndex="15" dir="r" state="o"/>
    <connection from="left0A0" to="A0B0" fromLane="0" toLane="0" via=":A0_16_0" tl="A0" linkIndex="16" dir="s" state="o"/>
    <connection from="left0A0" to="A0B0" fromLane="1" toLane="1" via=":A0_16_1" tl="A0" linkIndex="17" dir="s" state="o"/>
    <connection from="left0A0" to="A0A1" fromLane="1" toLane="1" via=":A0_18_0" tl="A0" linkIndex="18" dir="l" state="o"/>
    <connection from="left0A0" to="A0left0" fromLane="1" toLane="1" via=":A0_19_0" tl="A0" linkIndex="19" dir="t" state="o"/>
    <connection from="left1A1" to="A1A0" fromLane="0" toLane="0" via=":A1_15_0" tl="A1" linkIndex="15" dir="r" state="o"/>
    <connection from="left1A1" to="A1B1" fromLane="0" toLane="0" via=":A1_16_0" tl="A1" linkIndex="16" dir="s" state="o"/>
    <connection from="left1A1" to="A1B1" fromLane="1" toLane="1" via=":A1_16_1" tl="A1" linkIndex="17" dir="s" state="o"/>
    <connection from="left1A1" to="A1A2" fromLane="1" toLane="1" via=":A1_18_0" tl="A1" linkIndex="18" dir="l" state="o"/>
    <connection from="left1A1" to="A1left1" fromLane="1" toLane="1" via=":A1_19_0" tl="A1" linkIndex="19" dir="t" state="o"/>
    <connection from="left2A2" to="A2A1" fromLane="0" toLane="0" via=":A2_15_0" tl="A2" linkIndex="15" dir="r" state="o"/>
    <connection from="left2A2" to="A2B2" fromLane="0" toLane="0" via=":A2_16_0" tl="A2" linkIndex="16" dir="s" state="o"/>
    <connection from="left2A2" to="A2B2" fromLane="1" toLane="1" via=":A2_16_1" tl="A2" linkIndex="17" dir="s" state="o"/>
    <connection from="left2A2" to="A2A3" fromLane="1" toLane="1" via=":A2_18_0" tl="A2" linkIndex="18" dir="l" state="o"/>
    <connection from="left2A2" to="A2left2" fromLane="1" toLane="1" via=":A2_19_0" tl="A2" linkIndex="19" dir="t" state="o"/>
    <connection from="left3A3" to="A3A2" fromLane="0" toLane="0" via=":A3_15_0" tl="A3" linkIndex="15" dir="r" state="o"/>
    <connection from="left3A3" to="A3B3" fromLane="0" toLane="0" via=":A3_16_0" tl="A3" linkIndex="16" dir="s" state="o"/>
    <connection from="left3A3" to="A3B3" fromLane="1" toLane="1" via=":A3_16_1" tl="A3" linkIndex="17" dir="s" state="o"/>
    <connection from="left3A3" to="A3A4" fromLane="1" toLane="1" via=":A3_18_0" tl="A3" linkIndex="18" dir="l" state="o"/>
    <connection from="left3A3" to="A3left3" fromLane="1" toLane="1" via=":A3_19_0" tl="A3" linkIndex="19" dir="t" state="o"/>
    <connection from="left4A4" to="A4A3" fromLane="0" toLane="0" via=":A4_15_0" tl="A4" linkIndex="15" dir="r" state="o"/>
    <connection from="left4A4" to="A4B4" fromLane="0" toLane="0" via=":A4_16_0" tl="A4" linkIndex="16" dir="s" state="o"/>
    <connection from="left4A4" to="A4B4" fromLane="1" toLane="1" via=":A4_16_1" tl="A4" linkIndex="17" dir="s" state="o"/>
    <connection from="left4A4" to="A4top0" fromLane="1" toLane="1" via=":A4_18_0" tl="A4" linkIndex="18" dir="l" state="o"/>
    <connection from="left4A4" to="A4left4" fromLane="1" toLane="1" via=":A4_19_0" tl="A4" linkIndex="19" dir="t" state="o"/>
    <connection from="right0E0" to="E0E1" fromLane="0" toLane="0" via=":E0_5_0" tl="E0" linkIndex="5" dir="r" state="o"/>
    <connection from="right0E0" to="E0D0" fromLane="0" toLane="0" via=":E0_6_0" tl="E0" linkIndex="6" dir="s" state="o"/>
    <connection from="right0E0" to="E0D0" fromLane="1" toLane="1" via=":E0_6_1" tl="E0" linkIndex="7" dir="s" state="o"/>
    <connection from="right0E0" to="E0bottom4" fromLane="1" toLane="1" via=":E0_8_0" tl="E0" linkIndex="8" dir="l" state="o"/>
    <connection from="right0E0" to="E0right0" fromLane="1" toLane="1" via=":E0_9_0" tl="E0" linkIndex="9" dir="t" state="o"/>
    <connection from="right1E1" to="E1E2" fromLane="0" toLane="0" via=":E1_5_0" tl="E1" linkIndex="5" dir="r" state="o"/>
    <connection from="right1E1" to="E1D1" fromLane="0" toLane="0" via=":E1_6_0" tl="E1" linkIndex="6" dir="s" state="o"/>
    <connection from="right1E1" to="E1D1" fromLane="1" toLane="1" via=":E1_6_1" tl="E1" linkIndex="7" dir="s" state="o"/>
    <connection from="right1E1" to="E1E0" fromLane="1" toLane="1" via=":E1_8_0" tl="E1" linkIndex="8" dir="l" state="o"/>
    <connection from="right1E1" to="E1right1" fromLane="1" toLane="1" via=":E1_9_0" tl="E1" linkIndex="9" dir="t" state="o"/>
    <connection from="right2E2" to="E2E3" fromLane="0" toLane="0" via=":E2_5_0" tl="E2" linkIndex="5" dir="r" state="o"/>
    <connection from="right2E2" to="E2D2" fromLane="0" toLane="0" via=":E2_6_0" tl="E2" linkIndex="6" dir="s" state="o"/>
    <connection from="right2E2" to="E2D2" fromLane="1" toLane="1" via=":E2_6_1" tl="E2" linkIndex="7" dir="s" state="o"/>
    <connection from="right2E2" to="E2E1" fromLane="1" toLane="1" via=":E2_8_0" tl="E2" linkIndex="8" dir="l" state="o"/>
    <connection from="right2E2" to="E2right2" fromLane="1" toLane="1" via=":E2_9_0" tl="E2" linkIndex="9" dir="t" state="o"/>
    <connection from="right3E3" to="E3E4" fromLane="0" toLane="0" via=":E3_5_0" tl="E3" linkIndex="5" dir="r" state="o"/>
    <connection from="right3E3" to="E3D3" fromLane="0" toLane="0" via=":E3_6_0" tl="E3" linkIndex="6" dir="s" state="o"/>
    <connection from="right3E3" to="E3D3" fromLane="1" toLane="1" via=":E3_6_1" tl="E3" linkIndex="7" dir="s" state="o"/>
    <connection from="right3E3" to="E3E2" fromLane="1" toLane="1" via=":E3_8_0" tl="E3" linkIndex="8" dir="l" state="o"/>
    <connection from="right3E3" to="E3right3" fromLane="1" toLane="1" via=":E3_9_0" tl="E3" linkIndex="9" dir="t" state="o"/>
    <connection from="right4E4" to="E4top4" fromLane="0" toLane="0" via=":E4_5_0" tl="E4" linkIndex="5" dir="r" state="o"/>
    <connection from="right4E4" to="E4D4" fromLane="0" toLane="0" via=":E4_6_0" tl="E4" linkIndex="6" dir="s" state="o"/>
    <connection from="right4E4" to="E4D4" fromLane="1" toLane="1" via=":E4_6_1" tl="E4" linkIndex="7" dir="s" state="o"/>
    <connection from="right4E4" to="E4E3" fromLane="1" toLane="1" via=":E4_8_0" tl="E4" linkIndex="8" dir="l" state="o"/>
    <connection from="right4E4" to="E4right4" fromLane="1" toLane="1" via=":E4_9_0" tl="E4" linkIndex="9" dir="t" state="o"/>
    <connection from="top0A4" to="A4left4" fromLane="0" toLane="0" via=":A4_0_0" tl="A4" linkIndex="0" dir="r" state="O"/>
    <connection from="top0A4" to="A4A3" fromLane="0" toLane="0" via=":A4_1_0" tl="A4" linkIndex="1" dir="s" state="O"/>
    <connection from="top0A4" to="A4A3" fromLane="1" toLane="1" via=":A4_1_1" tl="A4" linkIndex="2" dir="s" state="O"/>
    <connection from="top0A4" to="A4B4" fromLane="1" toLane="1" via=":A4_3_0" tl="A4" linkIndex="3" dir="l" state="o"/>
    <connection from="top0A4" to="A4top0" fromLane="1" toLane="1" via=":A4_4_0" tl="A4" linkIndex="4" dir="t" state="o"/>
    <connection from="top1B4" to="B4A4" fromLane="0" toLane="0" via=":B4_0_0" tl="B4" linkIndex="0" dir="r" state="O"/>
    <connection from="top1B4" to="B4B3" fromLane="0" toLane="0" via=":B4_1_0" tl="B4" linkIndex="1" dir="s" state="O"/>
    <connection from="top1B4" to="B4B3" fromLane="1" toLane="1" via=":B4_1_1" tl="B4" linkIndex="2" dir="s" state="O"/>
    <connection from="top1B4" to="B4C4" fromLane="1" toLane="1" via=":B4_3_0" tl="B4" linkIndex="3" dir="l" state="o"/>
    <connection from="top1B4" to="B4top1" fromLane="1" toLane="1" via=":B4_4_0" tl="B4" linkIndex="4" dir="t" state="o"/>
    <connection from="top2C4" to="C4B4" fromLane="0" toLane="0" via=":C4_0_0" tl="C4" linkIndex="0" dir="r" state="O"/>
    <connection from="top2C4" to="C4C3" fromLane="0" toLane="0" via=":C4_1_0" tl="C4" linkIndex="1" dir="s" state="O"/>
    <connection from="top2C4" to="C4C3" fromLane="1" toLane="1" via=":C4_1_1" tl="C4" linkIndex="2" dir="s" state="O"/>
    <connection from="top2C4" to="C4D4" fromLane="1" toLane="1" via=":C4_3_0" tl="C4" linkIndex="3" dir="l" state="o"/>
    <connection from="top2C4" to="C4top2" fromLane="1" toLane="1" via=":C4_4_0" tl="C4" linkIndex="4" dir="t" state="o"/>
    <connection from="top3D4" to="D4C4" fromLane="0" toLane="0" via=":D4_0_0" tl="D4" linkIndex="0" dir="r" state="O"/>
    <connection from="top3D4" to="D4D3" fromLane="0" toLane="0" via=":D4_1_0" tl="D4" linkIndex="1" dir="s" state="O"/>
    <connection from="top3D4" to="D4D3" fromLane="1" toLane="1" via=":D4_1_1" tl="D4" linkIndex="2" dir="s" state="O"/>
    <connection from="top3D4" to="D4E4" fromLane="1" toLane="1" via=":D4_3_0" tl="D4" linkIndex="3" dir="l" state="o"/>
    <connection from="top3D4" to="D4top3" fromLane="1" toLane="1" via=":D4_4_0" tl="D4" linkIndex="4" dir="t" state="o"/>
    <connection from="top4E4" to="E4D4" fromLane="0" toLane="0" via=":E4_0_0" tl="E4" linkIndex="0" dir="r" state="O"/>
    <connection from="top4E4" to="E4E3" fromLane="0" toLane="0" via=":E4_1_0" tl="E4" linkIndex="1" dir="s" state="O"/>
    <connection from="top4E4" to="E4E3" fromLane="1" toLane="1" via=":E4_1_1" tl="E4" linkIndex="2" dir="s" state="O"/>
    <connection from="top4E4" to="E4right4" fromLane="1" toLane="1" via=":E4_3_0" tl="E4" linkIndex="3" dir="l" state="o"/>
    <connection from="top4E4" to="E4top4" fromLane="1" toLane="1" via=":E4_4_0" tl="E4" linkIndex="4" dir="t" state="o"/>

    <connection from=":A0_0" to="A0left0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A0_1" to="A0bottom0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_1" to="A0bottom0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A0_3" to="A0B0" fromLane="0" toLane="1" via=":A0_20_0" dir="l" state="m"/>
    <connection from=":A0_20" to="A0B0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A0_4" to="A0A1" fromLane="0" toLane="1" via=":A0_21_0" dir="t" state="m"/>
    <connection from=":A0_21" to="A0A1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":A0_5" to="A0A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A0_6" to="A0left0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_6" to="A0left0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A0_8" to="A0bottom0" fromLane="0" toLane="1" via=":A0_22_0" dir="l" state="m"/>
    <connection from=":A0_22" to="A0bottom0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A0_9" to="A0B0" fromLane="0" toLane="1" via=":A0_23_0" dir="t" state="m"/>
    <connection from=":A0_23" to="A0B0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":A0_10" to="A0B0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A0_11" to="A0A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_11" to="A0A1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A0_13" to="A0left0" fromLane="0" toLane="1" via=":A0_24_0" dir="l" state="m"/>
    <connection from=":A0_24" to="A0left0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A0_14" to="A0bottom0" fromLane="0" toLane="1" via=":A0_25_0" dir="t" state="m"/>
    <connection from=":A0_25" to="A0bottom0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":A0_15" to="A0bottom0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A0_16" to="A0B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_16" to="A0B0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A0_18" to="A0A1" fromLane="0" toLane="1" via=":A0_26_0" dir="l" state="m"/>
    <connection from=":A0_26" to="A0A1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A0_19" to="A0left0" fromLane="0" toLane="1" via=":A0_27_0" dir="t" state="m"/>
    <connection from=":A0_27" to="A0left0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":A1_0" to="A1left1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_1" to="A1A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_1" to="A1A0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_3" to="A1B1" fromLane="0" toLane="1" via=":A1_20_0" dir="l" state="m"/>
    <connection from=":A1_20" to="A1B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_4" to="A1A2" fromLane="0" toLane="1" via=":A1_21_0" dir="t" state="m"/>
    <connection from=":A1_21" to="A1A2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":A1_5" to="A1A2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_6" to="A1left1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_6" to="A1left1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_8" to="A1A0" fromLane="0" toLane="1" via=":A1_22_0" dir="l" state="m"/>
    <connection from=":A1_22" to="A1A0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_9" to="A1B1" fromLane="0" toLane="1" via=":A1_23_0" dir="t" state="m"/>
    <connection from=":A1_23" to="A1B1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":A1_10" to="A1B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_11" to="A1A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_11" to="A1A2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_13" to="A1left1" fromLane="0" toLane="1" via=":A1_24_0" dir="l" state="m"/>
    <connection from=":A1_24" to="A1left1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_14" to="A1A0" fromLane="0" toLane="1" via=":A1_25_0" dir="t" state="m"/>
    <connection from=":A1_25" to="A1A0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":A1_15" to="A1A0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_16" to="A1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_16" to="A1B1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_18" to="A1A2" fromLane="0" toLane="1" via=":A1_26_0" dir="l" state="m"/>
    <connection from=":A1_26" to="A1A2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_19" to="A1left1" fromLane="0" toLane="1" via=":A1_27_0" dir="t" state="m"/>
    <connection from=":A1_27" to="A1left1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":A2_0" to="A2left2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A2_1" to="A2A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_1" to="A2A1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A2_3" to="A2B2" fromLane="0" toLane="1" via=":A2_20_0" dir="l" state="m"/>
    <connection from=":A2_20" to="A2B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A2_4" to="A2A3" fromLane="0" toLane="1" via=":A2_21_0" dir="t" state="m"/>
    <connection from=":A2_21" to="A2A3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":A2_5" to="A2A3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A2_6" to="A2left2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_6" to="A2left2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A2_8" to="A2A1" fromLane="0" toLane="1" via=":A2_22_0" dir="l" state="m"/>
    <connection from=":A2_22" to="A2A1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A2_9" to="A2B2" fromLane="0" toLane="1" via=":A2_23_0" dir="t" state="m"/>
    <connection from=":A2_23" to="A2B2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":A2_10" to="A2B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A2_11" to="A2A3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_11" to="A2A3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A2_13" to="A2left2" fromLane="0" toLane="1" via=":A2_24_0" dir="l" state="m"/>
    <connection from=":A2_24" to="A2left2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A2_14" to="A2A1" fromLane="0" toLane="1" via=":A2_25_0" dir="t" state="m"/>
    <connection from=":A2_25" to="A2A1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":A2_15" to="A2A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A2_16" to="A2B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_16" to="A2B2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A2_18" to="A2A3" fromLane="0" toLane="1" via=":A2_26_0" dir="l" state="m"/>
    <connection from=":A2_26" to="A2A3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A2_19" to="A2left2" fromLane="0" toLane="1" via=":A2_27_0" dir="t" state="m"/>
    <connection from=":A2_27" to="A2left2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":A3_0" to="A3left3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A3_1" to="A3A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_1" to="A3A2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A3_3" to="A3B3" fromLane="0" toLane="1" via=":A3_20_0" dir="l" state="m"/>
    <connection from=":A3_20" to="A3B3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A3_4" to="A3A4" fromLane="0" toLane="1" via=":A3_21_0" dir="t" state="m"/>
    <connection from=":A3_21" to="A3A4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":A3_5" to="A3A4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A3_6" to="A3left3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_6" to="A3left3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A3_8" to="A3A2" fromLane="0" toLane="1" via=":A3_22_0" dir="l" state="m"/>
    <connection from=":A3_22" to="A3A2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A3_9" to="A3B3" fromLane="0" toLane="1" via=":A3_23_0" dir="t" state="m"/>
    <connection from=":A3_23" to="A3B3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":A3_10" to="A3B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A3_11" to="A3A4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_11" to="A3A4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A3_13" to="A3left3" fromLane="0" toLane="1" via=":A3_24_0" dir="l" state="m"/>
    <connection from=":A3_24" to="A3left3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A3_14" to="A3A2" fromLane="0" toLane="1" via=":A3_25_0" dir="t" state="m"/>
    <connection from=":A3_25" to="A3A2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":A3_15" to="A3A2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A3_16" to="A3B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_16" to="A3B3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A3_18" to="A3A4" fromLane="0" toLane="1" via=":A3_26_0" dir="l" state="m"/>
    <connection from=":A3_26" to="A3A4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A3_19" to="A3left3" fromLane="0" toLane="1" via=":A3_27_0" dir="t" state="m"/>
    <connection from=":A3_27" to="A3left3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":A4_0" to="A4left4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A4_1" to="A4A3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A4_1" to="A4A3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A4_3" to="A4B4" fromLane="0" toLane="1" via=":A4_20_0" dir="l" state="m"/>
    <connection from=":A4_20" to="A4B4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A4_4" to="A4top0" fromLane="0" toLane="1" via=":A4_21_0" dir="t" state="m"/>
    <connection from=":A4_21" to="A4top0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":A4_5" to="A4top0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A4_6" to="A4left4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A4_6" to="A4left4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A4_8" to="A4A3" fromLane="0" toLane="1" via=":A4_22_0" dir="l" state="m"/>
    <connection from=":A4_22" to="A4A3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A4_9" to="A4B4" fromLane="0" toLane="1" via=":A4_23_0" dir="t" state="m"/>
    <connection from=":A4_23" to="A4B4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":A4_10" to="A4B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A4_11" to="A4top0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A4_11" to="A4top0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A4_13" to="A4left4" fromLane="0" toLane="1" via=":A4_24_0" dir="l" state="m"/>
    <connection from=":A4_24" to="A4left4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A4_14" to="A4A3" fromLane="0" toLane="1" via=":A4_25_0" dir="t" state="m"/>
    <connection from=":A4_25" to="A4A3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":A4_15" to="A4A3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A4_16" to="A4B4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A4_16" to="A4B4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A4_18" to="A4top0" fromLane="0" toLane="1" via=":A4_26_0" dir="l" state="m"/>
    <connection from=":A4_26" to="A4top0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A4_19" to="A4left4" fromLane="0" toLane="1" via=":A4_27_0" dir="t" state="m"/>
    <connection from=":A4_27" to="A4left4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B0_0" to="B0A0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_1" to="B0bottom1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_1" to="B0bottom1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B0_3" to="B0C0" fromLane="0" toLane="1" via=":B0_20_0" dir="l" state="m"/>
    <connection from=":B0_20" to="B0C0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B0_4" to="B0B1" fromLane="0" toLane="1" via=":B0_21_0" dir="t" state="m"/>
    <connection from=":B0_21" to="B0B1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B0_5" to="B0B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_6" to="B0A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_6" to="B0A0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B0_8" to="B0bottom1" fromLane="0" toLane="1" via=":B0_22_0" dir="l" state="m"/>
    <connection from=":B0_22" to="B0bottom1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B0_9" to="B0C0" fromLane="0" toLane="1" via=":B0_23_0" dir="t" state="m"/>
    <connection from=":B0_23" to="B0C0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B0_10" to="B0C0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_11" to="B0B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_11" to="B0B1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B0_13" to="B0A0" fromLane="0" toLane="1" via=":B0_24_0" dir="l" state="m"/>
    <connection from=":B0_24" to="B0A0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B0_14" to="B0bottom1" fromLane="0" toLane="1" via=":B0_25_0" dir="t" state="m"/>
    <connection from=":B0_25" to="B0bottom1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B0_15" to="B0bottom1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_16" to="B0C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_16" to="B0C0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B0_18" to="B0B1" fromLane="0" toLane="1" via=":B0_26_0" dir="l" state="m"/>
    <connection from=":B0_26" to="B0B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B0_19" to="B0A0" fromLane="0" toLane="1" via=":B0_27_0" dir="t" state="m"/>
    <connection from=":B0_27" to="B0A0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B1_0" to="B1A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_1" to="B1B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_1" to="B1B0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_3" to="B1C1" fromLane="0" toLane="1" via=":B1_20_0" dir="l" state="m"/>
    <connection from=":B1_20" to="B1C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_4" to="B1B2" fromLane="0" toLane="1" via=":B1_21_0" dir="t" state="m"/>
    <connection from=":B1_21" to="B1B2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B1_5" to="B1B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_6" to="B1A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_6" to="B1A1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_8" to="B1B0" fromLane="0" toLane="1" via=":B1_22_0" dir="l" state="m"/>
    <connection from=":B1_22" to="B1B0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_9" to="B1C1" fromLane="0" toLane="1" via=":B1_23_0" dir="t" state="m"/>
    <connection from=":B1_23" to="B1C1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B1_10" to="B1C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_11" to="B1B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_11" to="B1B2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_13" to="B1A1" fromLane="0" toLane="1" via=":B1_24_0" dir="l" state="m"/>
    <connection from=":B1_24" to="B1A1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_14" to="B1B0" fromLane="0" toLane="1" via=":B1_25_0" dir="t" state="m"/>
    <connection from=":B1_25" to="B1B0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B1_15" to="B1B0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_16" to="B1C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_16" to="B1C1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_18" to="B1B2" fromLane="0" toLane="1" via=":B1_26_0" dir="l" state="m"/>
    <connection from=":B1_26" to="B1B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_19" to="B1A1" fromLane="0" toLane="1" via=":B1_27_0" dir="t" state="m"/>
    <connection from=":B1_27" to="B1A1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B2_0" to="B2A2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_1" to="B2B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_1" to="B2B1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2_3" to="B2C2" fromLane="0" toLane="1" via=":B2_20_0" dir="l" state="m"/>
    <connection from=":B2_20" to="B2C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_4" to="B2B3" fromLane="0" toLane="1" via=":B2_21_0" dir="t" state="m"/>
    <connection from=":B2_21" to="B2B3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B2_5" to="B2B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_6" to="B2A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_6" to="B2A2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2_8" to="B2B1" fromLane="0" toLane="1" via=":B2_22_0" dir="l" state="m"/>
    <connection from=":B2_22" to="B2B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_9" to="B2C2" fromLane="0" toLane="1" via=":B2_23_0" dir="t" state="m"/>
    <connection from=":B2_23" to="B2C2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B2_10" to="B2C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_11" to="B2B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_11" to="B2B3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2_13" to="B2A2" fromLane="0" toLane="1" via=":B2_24_0" dir="l" state="m"/>
    <connection from=":B2_24" to="B2A2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_14" to="B2B1" fromLane="0" toLane="1" via=":B2_25_0" dir="t" state="m"/>
    <connection from=":B2_25" to="B2B1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B2_15" to="B2B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_16" to="B2C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_16" to="B2C2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2_18" to="B2B3" fromLane="0" toLane="1" via=":B2_26_0" dir="l" state="m"/>
    <connection from=":B2_26" to="B2B3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_19" to="B2A2" fromLane="0" toLane="1" via=":B2_27_0" dir="t" state="m"/>
    <connection from=":B2_27" to="B2A2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B3_0" to="B3A3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_1" to="B3B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_1" to="B3B2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B3_3" to="B3C3" fromLane="0" toLane="1" via=":B3_20_0" dir="l" state="m"/>
    <connection from=":B3_20" to="B3C3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B3_4" to="B3B4" fromLane="0" toLane="1" via=":B3_21_0" dir="t" state="m"/>
    <connection from=":B3_21" to="B3B4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B3_5" to="B3B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_6" to="B3A3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_6" to="B3A3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B3_8" to="B3B2" fromLane="0" toLane="1" via=":B3_22_0" dir="l" state="m"/>
    <connection from=":B3_22" to="B3B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B3_9" to="B3C3" fromLane="0" toLane="1" via=":B3_23_0" dir="t" state="m"/>
    <connection from=":B3_23" to="B3C3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B3_10" to="B3C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_11" to="B3B4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_11" to="B3B4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B3_13" to="B3A3" fromLane="0" toLane="1" via=":B3_24_0" dir="l" state="m"/>
    <connection from=":B3_24" to="B3A3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B3_14" to="B3B2" fromLane="0" toLane="1" via=":B3_25_0" dir="t" state="m"/>
    <connection from=":B3_25" to="B3B2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B3_15" to="B3B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_16" to="B3C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_16" to="B3C3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B3_18" to="B3B4" fromLane="0" toLane="1" via=":B3_26_0" dir="l" state="m"/>
    <connection from=":B3_26" to="B3B4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B3_19" to="B3A3" fromLane="0" toLane="1" via=":B3_27_0" dir="t" state="m"/>
    <connection from=":B3_27" to="B3A3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B4_0" to="B4A4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_1" to="B4B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_1" to="B4B3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B4_3" to="B4C4" fromLane="0" toLane="1" via=":B4_20_0" dir="l" state="m"/>
    <connection from=":B4_20" to="B4C4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B4_4" to="B4top1" fromLane="0" toLane="1" via=":B4_21_0" dir="t" state="m"/>
    <connection from=":B4_21" to="B4top1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B4_5" to="B4top1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_6" to="B4A4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_6" to="B4A4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B4_8" to="B4B3" fromLane="0" toLane="1" via=":B4_22_0" dir="l" state="m"/>
    <connection from=":B4_22" to="B4B3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B4_9" to="B4C4" fromLane="0" toLane="1" via=":B4_23_0" dir="t" state="m"/>
    <connection from=":B4_23" to="B4C4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B4_10" to="B4C4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_11" to="B4top1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_11" to="B4top1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B4_13" to="B4A4" fromLane="0" toLane="1" via=":B4_24_0" dir="l" state="m"/>
    <connection from=":B4_24" to="B4A4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B4_14" to="B4B3" fromLane="0" toLane="1" via=":B4_25_0" dir="t" state="m"/>
    <connection from=":B4_25" to="B4B3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B4_15" to="B4B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_16" to="B4C4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_16" to="B4C4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B4_18" to="B4top1" fromLane="0" toLane="1" via=":B4_26_0" dir="l" state="m"/>
    <connection from=":B4_26" to="B4top1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B4_19" to="B4A4" fromLane="0" toLane="1" via=":B4_27_0" dir="t" state="m"/>
    <connection from=":B4_27" to="B4A4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C0_0" to="C0B0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C0_1" to="C0bottom2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_1" to="C0bottom2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C0_3" to="C0D0" fromLane="0" toLane="1" via=":C0_20_0" dir="l" state="m"/>
    <connection from=":C0_20" to="C0D0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C0_4" to="C0C1" fromLane="0" toLane="1" via=":C0_21_0" dir="t" state="m"/>
    <connection from=":C0_21" to="C0C1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C0_5" to="C0C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C0_6" to="C0B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_6" to="C0B0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C0_8" to="C0bottom2" fromLane="0" toLane="1" via=":C0_22_0" dir="l" state="m"/>
    <connection from=":C0_22" to="C0bottom2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C0_9" to="C0D0" fromLane="0" toLane="1" via=":C0_23_0" dir="t" state="m"/>
    <connection from=":C0_23" to="C0D0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C0_10" to="C0D0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C0_11" to="C0C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_11" to="C0C1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C0_13" to="C0B0" fromLane="0" toLane="1" via=":C0_24_0" dir="l" state="m"/>
    <connection from=":C0_24" to="C0B0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C0_14" to="C0bottom2" fromLane="0" toLane="1" via=":C0_25_0" dir="t" state="m"/>
    <connection from=":C0_25" to="C0bottom2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C0_15" to="C0bottom2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C0_16" to="C0D0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_16" to="C0D0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C0_18" to="C0C1" fromLane="0" toLane="1" via=":C0_26_0" dir="l" state="m"/>
    <connection from=":C0_26" to="C0C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C0_19" to="C0B0" fromLane="0" toLane="1" via=":C0_27_0" dir="t" state="m"/>
    <connection from=":C0_27" to="C0B0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C1_0" to="C1B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_1" to="C1C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_1" to="C1C0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1_3" to="C1D1" fromLane="0" toLane="1" via=":C1_20_0" dir="l" state="m"/>
    <connection from=":C1_20" to="C1D1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_4" to="C1C2" fromLane="0" toLane="1" via=":C1_21_0" dir="t" state="m"/>
    <connection from=":C1_21" to="C1C2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C1_5" to="C1C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_6" to="C1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_6" to="C1B1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1_8" to="C1C0" fromLane="0" toLane="1" via=":C1_22_0" dir="l" state="m"/>
    <connection from=":C1_22" to="C1C0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_9" to="C1D1" fromLane="0" toLane="1" via=":C1_23_0" dir="t" state="m"/>
    <connection from=":C1_23" to="C1D1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C1_10" to="C1D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_11" to="C1C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_11" to="C1C2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1_13" to="C1B1" fromLane="0" toLane="1" via=":C1_24_0" dir="l" state="m"/>
    <connection from=":C1_24" to="C1B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_14" to="C1C0" fromLane="0" toLane="1" via=":C1_25_0" dir="t" state="m"/>
    <connection from=":C1_25" to="C1C0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C1_15" to="C1C0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_16" to="C1D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_16" to="C1D1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1_18" to="C1C2" fromLane="0" toLane="1" via=":C1_26_0" dir="l" state="m"/>
    <connection from=":C1_26" to="C1C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_19" to="C1B1" fromLane="0" toLane="1" via=":C1_27_0" dir="t" state="m"/>
    <connection from=":C1_27" to="C1B1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C2_0" to="C2B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_1" to="C2C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_1" to="C2C1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C2_3" to="C2D2" fromLane="0" toLane="1" via=":C2_20_0" dir="l" state="m"/>
    <connection from=":C2_20" to="C2D2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_4" to="C2C3" fromLane="0" toLane="1" via=":C2_21_0" dir="t" state="m"/>
    <connection from=":C2_21" to="C2C3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C2_5" to="C2C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_6" to="C2B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_6" to="C2B2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C2_8" to="C2C1" fromLane="0" toLane="1" via=":C2_22_0" dir="l" state="m"/>
    <connection from=":C2_22" to="C2C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_9" to="C2D2" fromLane="0" toLane="1" via=":C2_23_0" dir="t" state="m"/>
    <connection from=":C2_23" to="C2D2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C2_10" to="C2D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_11" to="C2C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_11" to="C2C3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C2_13" to="C2B2" fromLane="0" toLane="1" via=":C2_24_0" dir="l" state="m"/>
    <connection from=":C2_24" to="C2B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_14" to="C2C1" fromLane="0" toLane="1" via=":C2_25_0" dir="t" state="m"/>
    <connection from=":C2_25" to="C2C1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C2_15" to="C2C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_16" to="C2D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_16" to="C2D2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C2_18" to="C2C3" fromLane="0" toLane="1" via=":C2_26_0" dir="l" state="m"/>
    <connection from=":C2_26" to="C2C3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_19" to="C2B2" fromLane="0" toLane="1" via=":C2_27_0" dir="t" state="m"/>
    <connection from=":C2_27" to="C2B2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C3_0" to="C3B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_1" to="C3C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_1" to="C3C2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C3_3" to="C3D3" fromLane="0" toLane="1" via=":C3_20_0" dir="l" state="m"/>
    <connection from=":C3_20" to="C3D3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C3_4" to="C3C4" fromLane="0" toLane="1" via=":C3_21_0" dir="t" state="m"/>
    <connection from=":C3_21" to="C3C4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C3_5" to="C3C4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_6" to="C3B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_6" to="C3B3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C3_8" to="C3C2" fromLane="0" toLane="1" via=":C3_22_0" dir="l" state="m"/>
    <connection from=":C3_22" to="C3C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C3_9" to="C3D3" fromLane="0" toLane="1" via=":C3_23_0" dir="t" state="m"/>
    <connection from=":C3_23" to="C3D3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C3_10" to="C3D3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_11" to="C3C4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_11" to="C3C4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C3_13" to="C3B3" fromLane="0" toLane="1" via=":C3_24_0" dir="l" state="m"/>
    <connection from=":C3_24" to="C3B3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C3_14" to="C3C2" fromLane="0" toLane="1" via=":C3_25_0" dir="t" state="m"/>
    <connection from=":C3_25" to="C3C2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C3_15" to="C3C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_16" to="C3D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_16" to="C3D3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C3_18" to="C3C4" fromLane="0" toLane="1" via=":C3_26_0" dir="l" state="m"/>
    <connection from=":C3_26" to="C3C4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C3_19" to="C3B3" fromLane="0" toLane="1" via=":C3_27_0" dir="t" state="m"/>
    <connection from=":C3_27" to="C3B3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C4_0" to="C4B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C4_1" to="C4C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_1" to="C4C3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C4_3" to="C4D4" fromLane="0" toLane="1" via=":C4_20_0" dir="l" state="m"/>
    <connection from=":C4_20" to="C4D4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C4_4" to="C4top2" fromLane="0" toLane="1" via=":C4_21_0" dir="t" state="m"/>
    <connection from=":C4_21" to="C4top2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C4_5" to="C4top2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C4_6" to="C4B4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_6" to="C4B4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C4_8" to="C4C3" fromLane="0" toLane="1" via=":C4_22_0" dir="l" state="m"/>
    <connection from=":C4_22" to="C4C3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C4_9" to="C4D4" fromLane="0" toLane="1" via=":C4_23_0" dir="t" state="m"/>
    <connection from=":C4_23" to="C4D4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C4_10" to="C4D4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C4_11" to="C4top2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_11" to="C4top2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C4_13" to="C4B4" fromLane="0" toLane="1" via=":C4_24_0" dir="l" state="m"/>
    <connection from=":C4_24" to="C4B4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C4_14" to="C4C3" fromLane="0" toLane="1" via=":C4_25_0" dir="t" state="m"/>
    <connection from=":C4_25" to="C4C3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C4_15" to="C4C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C4_16" to="C4D4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_16" to="C4D4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C4_18" to="C4top2" fromLane="0" toLane="1" via=":C4_26_0" dir="l" state="m"/>
    <connection from=":C4_26" to="C4top2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C4_19" to="C4B4" fromLane="0" toLane="1" via=":C4_27_0" dir="t" state="m"/>
    <connection from=":C4_27" to="C4B4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":D0_0" to="D0C0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D0_1" to="D0bottom3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_1" to="D0bottom3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D0_3" to="D0E0" fromLane="0" toLane="1" via=":D0_20_0" dir="l" state="m"/>
    <connection from=":D0_20" to="D0E0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D0_4" to="D0D1" fromLane="0" toLane="1" via=":D0_21_0" dir="t" state="m"/>
    <connection from=":D0_21" to="D0D1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":D0_5" to="D0D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D0_6" to="D0C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_6" to="D0C0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D0_8" to="D0bottom3" fromLane="0" toLane="1" via=":D0_22_0" dir="l" state="m"/>
    <connection from=":D0_22" to="D0bottom3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D0_9" to="D0E0" fromLane="0" toLane="1" via=":D0_23_0" dir="t" state="m"/>
    <connection from=":D0_23" to="D0E0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":D0_10" to="D0E0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D0_11" to="D0D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_11" to="D0D1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D0_13" to="D0C0" fromLane="0" toLane="1" via=":D0_24_0" dir="l" state="m"/>
    <connection from=":D0_24" to="D0C0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D0_14" to="D0bottom3" fromLane="0" toLane="1" via=":D0_25_0" dir="t" state="m"/>
    <connection from=":D0_25" to="D0bottom3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":D0_15" to="D0bottom3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D0_16" to="D0E0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_16" to="D0E0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D0_18" to="D0D1" fromLane="0" toLane="1" via=":D0_26_0" dir="l" state="m"/>
    <connection from=":D0_26" to="D0D1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D0_19" to="D0C0" fromLane="0" toLane="1" via=":D0_27_0" dir="t" state="m"/>
    <connection from=":D0_27" to="D0C0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":D1_0" to="D1C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_1" to="D1D0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_1" to="D1D0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D1_3" to="D1E1" fromLane="0" toLane="1" via=":D1_20_0" dir="l" state="m"/>
    <connection from=":D1_20" to="D1E1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D1_4" to="D1D2" fromLane="0" toLane="1" via=":D1_21_0" dir="t" state="m"/>
    <connection from=":D1_21" to="D1D2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":D1_5" to="D1D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_6" to="D1C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_6" to="D1C1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D1_8" to="D1D0" fromLane="0" toLane="1" via=":D1_22_0" dir="l" state="m"/>
    <connection from=":D1_22" to="D1D0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D1_9" to="D1E1" fromLane="0" toLane="1" via=":D1_23_0" dir="t" state="m"/>
    <connection from=":D1_23" to="D1E1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":D1_10" to="D1E1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_11" to="D1D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_11" to="D1D2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D1_13" to="D1C1" fromLane="0" toLane="1" via=":D1_24_0" dir="l" state="m"/>
    <connection from=":D1_24" to="D1C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D1_14" to="D1D0" fromLane="0" toLane="1" via=":D1_25_0" dir="t" state="m"/>
    <connection from=":D1_25" to="D1D0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":D1_15" to="D1D0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_16" to="D1E1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_16" to="D1E1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D1_18" to="D1D2" fromLane="0" toLane="1" via=":D1_26_0" dir="l" state="m"/>
    <connection from=":D1_26" to="D1D2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D1_19" to="D1C1" fromLane="0" toLane="1" via=":D1_27_0" dir="t" state="m"/>
    <connection from=":D1_27" to="D1C1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":D2_0" to="D2C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_1" to="D2D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_1" to="D2D1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D2_3" to="D2E2" fromLane="0" toLane="1" via=":D2_20_0" dir="l" state="m"/>
    <connection from=":D2_20" to="D2E2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D2_4" to="D2D3" fromLane="0" toLane="1" via=":D2_21_0" dir="t" state="m"/>
    <connection from=":D2_21" to="D2D3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":D2_5" to="D2D3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_6" to="D2C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_6" to="D2C2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D2_8" to="D2D1" fromLane="0" toLane="1" via=":D2_22_0" dir="l" state="m"/>
    <connection from=":D2_22" to="D2D1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D2_9" to="D2E2" fromLane="0" toLane="1" via=":D2_23_0" dir="t" state="m"/>
    <connection from=":D2_23" to="D2E2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":D2_10" to="D2E2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_11" to="D2D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_11" to="D2D3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D2_13" to="D2C2" fromLane="0" toLane="1" via=":D2_24_0" dir="l" state="m"/>
    <connection from=":D2_24" to="D2C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D2_14" to="D2D1" fromLane="0" toLane="1" via=":D2_25_0" dir="t" state="m"/>
    <connection from=":D2_25" to="D2D1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":D2_15" to="D2D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_16" to="D2E2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_16" to="D2E2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D2_18" to="D2D3" fromLane="0" toLane="1" via=":D2_26_0" dir="l" state="m"/>
    <connection from=":D2_26" to="D2D3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D2_19" to="D2C2" fromLane="0" toLane="1" via=":D2_27_0" dir="t" state="m"/>
    <connection from=":D2_27" to="D2C2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":D3_0" to="D3C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D3_1" to="D3D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_1" to="D3D2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D3_3" to="D3E3" fromLane="0" toLane="1" via=":D3_20_0" dir="l" state="m"/>
    <connection from=":D3_20" to="D3E3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D3_4" to="D3D4" fromLane="0" toLane="1" via=":D3_21_0" dir="t" state="m"/>
    <connection from=":D3_21" to="D3D4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":D3_5" to="D3D4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D3_6" to="D3C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_6" to="D3C3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D3_8" to="D3D2" fromLane="0" toLane="1" via=":D3_22_0" dir="l" state="m"/>
    <connection from=":D3_22" to="D3D2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D3_9" to="D3E3" fromLane="0" toLane="1" via=":D3_23_0" dir="t" state="m"/>
    <connection from=":D3_23" to="D3E3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":D3_10" to="D3E3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D3_11" to="D3D4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_11" to="D3D4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D3_13" to="D3C3" fromLane="0" toLane="1" via=":D3_24_0" dir="l" state="m"/>
    <connection from=":D3_24" to="D3C3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D3_14" to="D3D2" fromLane="0" toLane="1" via=":D3_25_0" dir="t" state="m"/>
    <connection from=":D3_25" to="D3D2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":D3_15" to="D3D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D3_16" to="D3E3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_16" to="D3E3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D3_18" to="D3D4" fromLane="0" toLane="1" via=":D3_26_0" dir="l" state="m"/>
    <connection from=":D3_26" to="D3D4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D3_19" to="D3C3" fromLane="0" toLane="1" via=":D3_27_0" dir="t" state="m"/>
    <connection from=":D3_27" to="D3C3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":D4_0" to="D4C4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D4_1" to="D4D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_1" to="D4D3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D4_3" to="D4E4" fromLane="0" toLane="1" via=":D4_20_0" dir="l" state="m"/>
    <connection from=":D4_20" to="D4E4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D4_4" to="D4top3" fromLane="0" toLane="1" via=":D4_21_0" dir="t" state="m"/>
    <connection from=":D4_21" to="D4top3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":D4_5" to="D4top3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D4_6" to="D4C4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_6" to="D4C4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D4_8" to="D4D3" fromLane="0" toLane="1" via=":D4_22_0" dir="l" state="m"/>
    <connection from=":D4_22" to="D4D3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D4_9" to="D4E4" fromLane="0" toLane="1" via=":D4_23_0" dir="t" state="m"/>
    <connection from=":D4_23" to="D4E4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":D4_10" to="D4E4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D4_11" to="D4top3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_11" to="D4top3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D4_13" to="D4C4" fromLane="0" toLane="1" via=":D4_24_0" dir="l" state="m"/>
    <connection from=":D4_24" to="D4C4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D4_14" to="D4D3" fromLane="0" toLane="1" via=":D4_25_0" dir="t" state="m"/>
    <connection from=":D4_25" to="D4D3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":D4_15" to="D4D3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D4_16" to="D4E4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_16" to="D4E4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D4_18" to="D4top3" fromLane="0" toLane="1" via=":D4_26_0" dir="l" state="m"/>
    <connection from=":D4_26" to="D4top3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D4_19" to="D4C4" fromLane="0" toLane="1" via=":D4_27_0" dir="t" state="m"/>
    <connection from=":D4_27" to="D4C4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":E0_0" to="E0D0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E0_1" to="E0bottom4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E0_1" to="E0bottom4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E0_3" to="E0right0" fromLane="0" toLane="1" via=":E0_20_0" dir="l" state="m"/>
    <connection from=":E0_20" to="E0right0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E0_4" to="E0E1" fromLane="0" toLane="1" via=":E0_21_0" dir="t" state="m"/>
    <connection from=":E0_21" to="E0E1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":E0_5" to="E0E1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E0_6" to="E0D0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E0_6" to="E0D0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E0_8" to="E0bottom4" fromLane="0" toLane="1" via=":E0_22_0" dir="l" state="m"/>
    <connection from=":E0_22" to="E0bottom4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E0_9" to="E0right0" fromLane="0" toLane="1" via=":E0_23_0" dir="t" state="m"/>
    <connection from=":E0_23" to="E0right0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":E0_10" to="E0right0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E0_11" to="E0E1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E0_11" to="E0E1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E0_13" to="E0D0" fromLane="0" toLane="1" via=":E0_24_0" dir="l" state="m"/>
    <connection from=":E0_24" to="E0D0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E0_14" to="E0bottom4" fromLane="0" toLane="1" via=":E0_25_0" dir="t" state="m"/>
    <connection from=":E0_25" to="E0bottom4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":E0_15" to="E0bottom4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E0_16" to="E0right0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E0_16" to="E0right0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E0_18" to="E0E1" fromLane="0" toLane="1" via=":E0_26_0" dir="l" state="m"/>
    <connection from=":E0_26" to="E0E1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E0_19" to="E0D0" fromLane="0" toLane="1" via=":E0_27_0" dir="t" state="m"/>
    <connection from=":E0_27" to="E0D0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":E1_0" to="E1D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E1_1" to="E1E0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_1" to="E1E0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E1_3" to="E1right1" fromLane="0" toLane="1" via=":E1_20_0" dir="l" state="m"/>
    <connection from=":E1_20" to="E1right1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E1_4" to="E1E2" fromLane="0" toLane="1" via=":E1_21_0" dir="t" state="m"/>
    <connection from=":E1_21" to="E1E2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":E1_5" to="E1E2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E1_6" to="E1D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_6" to="E1D1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E1_8" to="E1E0" fromLane="0" toLane="1" via=":E1_22_0" dir="l" state="m"/>
    <connection from=":E1_22" to="E1E0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E1_9" to="E1right1" fromLane="0" toLane="1" via=":E1_23_0" dir="t" state="m"/>
    <connection from=":E1_23" to="E1right1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":E1_10" to="E1right1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E1_11" to="E1E2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_11" to="E1E2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E1_13" to="E1D1" fromLane="0" toLane="1" via=":E1_24_0" dir="l" state="m"/>
    <connection from=":E1_24" to="E1D1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E1_14" to="E1E0" fromLane="0" toLane="1" via=":E1_25_0" dir="t" state="m"/>
    <connection from=":E1_25" to="E1E0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":E1_15" to="E1E0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E1_16" to="E1right1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_16" to="E1right1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E1_18" to="E1E2" fromLane="0" toLane="1" via=":E1_26_0" dir="l" state="m"/>
    <connection from=":E1_26" to="E1E2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E1_19" to="E1D1" fromLane="0" toLane="1" via=":E1_27_0" dir="t" state="m"/>
    <connection from=":E1_27" to="E1D1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":E2_0" to="E2D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E2_1" to="E2E1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E2_1" to="E2E1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E2_3" to="E2right2" fromLane="0" toLane="1" via=":E2_20_0" dir="l" state="m"/>
    <connection from=":E2_20" to="E2right2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E2_4" to="E2E3" fromLane="0" toLane="1" via=":E2_21_0" dir="t" state="m"/>
    <connection from=":E2_21" to="E2E3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":E2_5" to="E2E3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E2_6" to="E2D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E2_6" to="E2D2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E2_8" to="E2E1" fromLane="0" toLane="1" via=":E2_22_0" dir="l" state="m"/>
    <connection from=":E2_22" to="E2E1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E2_9" to="E2right2" fromLane="0" toLane="1" via=":E2_23_0" dir="t" state="m"/>
    <connection from=":E2_23" to="E2right2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":E2_10" to="E2right2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E2_11" to="E2E3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E2_11" to="E2E3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E2_13" to="E2D2" fromLane="0" toLane="1" via=":E2_24_0" dir="l" state="m"/>
    <connection from=":E2_24" to="E2D2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E2_14" to="E2E1" fromLane="0" toLane="1" via=":E2_25_0" dir="t" state="m"/>
    <connection from=":E2_25" to="E2E1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":E2_15" to="E2E1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E2_16" to="E2right2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E2_16" to="E2right2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E2_18" to="E2E3" fromLane="0" toLane="1" via=":E2_26_0" dir="l" state="m"/>
    <connection from=":E2_26" to="E2E3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E2_19" to="E2D2" fromLane="0" toLane="1" via=":E2_27_0" dir="t" state="m"/>
    <connection from=":E2_27" to="E2D2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":E3_0" to="E3D3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E3_1" to="E3E2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E3_1" to="E3E2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E3_3" to="E3right3" fromLane="0" toLane="1" via=":E3_20_0" dir="l" state="m"/>
    <connection from=":E3_20" to="E3right3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E3_4" to="E3E4" fromLane="0" toLane="1" via=":E3_21_0" dir="t" state="m"/>
    <connection from=":E3_21" to="E3E4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":E3_5" to="E3E4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E3_6" to="E3D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E3_6" to="E3D3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E3_8" to="E3E2" fromLane="0" toLane="1" via=":E3_22_0" dir="l" state="m"/>
    <connection from=":E3_22" to="E3E2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E3_9" to="E3right3" fromLane="0" toLane="1" via=":E3_23_0" dir="t" state="m"/>
    <connection from=":E3_23" to="E3right3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":E3_10" to="E3right3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E3_11" to="E3E4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E3_11" to="E3E4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E3_13" to="E3D3" fromLane="0" toLane="1" via=":E3_24_0" dir="l" state="m"/>
    <connection from=":E3_24" to="E3D3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E3_14" to="E3E2" fromLane="0" toLane="1" via=":E3_25_0" dir="t" state="m"/>
    <connection from=":E3_25" to="E3E2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":E3_15" to="E3E2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E3_16" to="E3right3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E3_16" to="E3right3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E3_18" to="E3E4" fromLane="0" toLane="1" via=":E3_26_0" dir="l" state="m"/>
    <connection from=":E3_26" to="E3E4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E3_19" to="E3D3" fromLane="0" toLane="1" via=":E3_27_0" dir="t" state="m"/>
    <connection from=":E3_27" to="E3D3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":E4_0" to="E4D4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E4_1" to="E4E3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E4_1" to="E4E3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E4_3" to="E4right4" fromLane="0" toLane="1" via=":E4_20_0" dir="l" state="m"/>
    <connection from=":E4_20" to="E4right4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E4_4" to="E4top4" fromLane="0" toLane="1" via=":E4_21_0" dir="t" state="m"/>
    <connection from=":E4_21" to="E4top4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":E4_5" to="E4top4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E4_6" to="E4D4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E4_6" to="E4D4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E4_8" to="E4E3" fromLane="0" toLane="1" via=":E4_22_0" dir="l" state="m"/>
    <connection from=":E4_22" to="E4E3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E4_9" to="E4right4" fromLane="0" toLane="1" via=":E4_23_0" dir="t" state="m"/>
    <connection from=":E4_23" to="E4right4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":E4_10" to="E4right4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E4_11" to="E4top4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E4_11" to="E4top4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E4_13" to="E4D4" fromLane="0" toLane="1" via=":E4_24_0" dir="l" state="m"/>
    <connection from=":E4_24" to="E4D4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E4_14" to="E4E3" fromLane="0" toLane="1" via=":E4_25_0" dir="t" state="m"/>
    <connection from=":E4_25" to="E4E3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":E4_15" to="E4E3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E4_16" to="E4right4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E4_16" to="E4right4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E4_18" to="E4top4" fromLane="0" toLane="1" via=":E4_26_0" dir="l" state="m"/>
    <connection from=":E4_26" to="E4top4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E4_19" to="E4D4" fromLane="0" toLane="1" via=":E4_27_0" dir="t" state="m"/>
    <connection from=":E4_27" to="E4D4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":bottom0_0" to="bottom0A0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":bottom1_0" to="bottom1B0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":bottom2_0" to="bottom2C0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":bottom3_0" to="bottom3D0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":bottom4_0" to="bottom4E0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":left0_0" to="left0A0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":left1_0" to="left1A1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":left2_0" to="left2A2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":left3_0" to="left3A3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":left4_0" to="left4A4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":right0_0" to="right0E0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":right1_0" to="right1E1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":right2_0" to="right2E2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":right3_0" to="right3E3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":right4_0" to="right4E4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":top0_0" to="top0A4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":top1_0" to="top1B4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":top2_0" to="top2C4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":top3_0" to="top3D4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":top4_0" to="top4E4" fromLane="0" toLane="1" dir="t" state="M"/>

</net>
