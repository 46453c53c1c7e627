<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-16T08:40:37.027299+00:00 by Eclipse SUMO polyconvert 1.28.0
<polyconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/polyconvertConfiguration.xsd">

    <input>
        <net-file value="city.net.xml"/>
        <osm-files value="/work/wt-osm/networks/city/city.osm"/>
        <type-file value="osm_buildings.typ.xml"/>
    </input>

    <output>
        <output-file value="city.poly.xml"/>
    </output>

    <processing>
        <all-attributes value="true"/>
    </processing>

    <building_defaults>
        <discard value="true"/>
    </building_defaults>

</polyconvertConfiguration>
-->

<additional xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/additional_file.xsd">
    <location netOffset="-691513.87,-5334712.40" convBoundary="-12.07,-19.55,1123.47,1079.76" origBoundary="11.574503,48.136536,11.589557,48.146287" projParameter="+proj=utm +zone=32 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>

    <poly id="1000" type="building" color="255,230,230" fill="1" layer="-1.00" shape="254.224198,263.497486 267.855662,262.063132 269.009043,272.972039 255.377604,274.406389 254.224198,263.497486">
        <param key="building" value="yes"/>
        <param key="building:levels" value="12"/>
    </poly>
    <poly id="1005" type="building" color="255,230,230" fill="1" height="33.40" layer="-1.00" shape="212.995836,235.557163 226.522463,234.141445 227.982237,247.908898 214.448203,249.324362 212.995836,235.557163">
        <param key="building" value="yes"/>
        <param key="height" value="33.4"/>
    </poly>
    <poly id="1010" type="building" color="255,230,230" fill="1" height="39.30" layer="-1.00" shape="268.371626,305.082931 276.390391,289.808628 290.310920,297.073535 282.292124,312.347820 268.371626,305.082931">
        <param key="building" value="yes"/>
        <param key="height" value="39.3"/>
    </poly>
    <poly id="1015" type="building" color="255,230,230" fill="1" layer="-1.00" shape="276.311343,287.280345 282.142523,276.171744 296.216682,283.519699 290.378041,294.628037 276.311343,287.280345">
        <param key="building" value="yes"/>
        <param key="building:levels" value="10"/>
    </poly>
    <poly id="1020" type="building" color="255,230,230" fill="1" layer="-1.00" shape="208.035044,352.215168 222.955620,359.190784 218.641459,368.369843 203.720904,361.394237 208.035044,352.215168">
        <param key="building" value="yes"/>
        <param key="building:levels" value="7"/>
    </poly>
    <poly id="1025" type="building" color="255,230,230" fill="1" height="18.40" layer="-1.00" shape="224.648171,360.682800 236.129972,366.052262 230.388897,378.254282 218.907117,372.884830 224.648171,360.682800">
        <param key="building" value="yes"/>
        <param key="height" value="18.4"/>
    </poly>
    <poly id="1030" type="building" color="255,230,230" fill="1" layer="-1.00" shape="239.095980,367.764998 257.623683,376.430439 250.206811,392.192240 231.679152,383.526822 239.095980,367.764998">
        <param key="building" value="yes"/>
        <param key="building:levels" value="9"/>
    </poly>
    <poly id="1035" type="building" color="255,230,230" fill="1" height="37.90" layer="-1.00" shape="261.701417,377.412763 278.383940,380.698108 275.103138,397.255032 258.428101,393.969945 261.701417,377.412763">
        <param key="building" value="yes"/>
        <param key="height" value="37.9"/>
    </poly>
    <poly id="1040" type="building" color="255,230,230" fill="1" height="23.90" layer="-1.00" shape="271.826419,338.855334 292.208203,342.865579 288.720853,360.472553 268.346569,356.462569 271.826419,338.855334">
        <param key="building" value="yes"/>
        <param key="height" value="23.9"/>
    </poly>
    <poly id="1045" type="building" color="255,230,230" fill="1" height="24.70" layer="-1.00" shape="293.627138,352.737545 309.451698,355.849563 307.354346,366.426928 291.537254,363.315165 293.627138,352.737545">
        <param key="building" value="yes"/>
        <param key="height" value="24.7"/>
    </poly>
    <poly id="1050" type="building" color="255,230,230" fill="1" layer="-1.00" shape="176.507658,508.982407 186.521142,515.938110 178.770151,527.015812 168.764490,520.049258 176.507658,508.982407">
        <param key="building" value="yes"/>
        <param key="building:levels" value="8"/>
    </poly>
    <poly id="1055" type="building" color="255,230,230" fill="1" layer="-1.00" shape="187.181202,517.573524 200.651107,526.937102 193.040323,537.830343 179.570434,528.466782 187.181202,517.573524">
        <param key="building" value="yes"/>
        <param key="building:levels" value="7"/>
    </poly>
    <poly id="1060" type="building" color="255,230,230" fill="1" layer="-1.00" shape="185.893190,498.905213 209.753309,497.546614 210.626391,512.818681 186.773773,514.177524 185.893190,498.905213">
        <param key="building" value="yes"/>
        <param key="building:levels" value="4"/>
    </poly>
    <poly id="1065" type="building" color="255,230,230" fill="1" height="12.30" layer="-1.00" shape="146.502126,470.848843 173.742361,469.291839 174.655314,485.154915 147.415526,486.700799 146.502126,470.848843">
        <param key="building" value="yes"/>
        <param key="height" value="12.3"/>
    </poly>
    <poly id="1070" type="building" color="255,230,230" fill="1" layer="-1.00" shape="175.027184,472.283328 197.753420,470.986801 198.478305,483.572499 175.744680,484.868772 175.027184,472.283328">
        <param key="building" value="yes"/>
        <param key="building:levels" value="4"/>
    </poly>
    <poly id="1075" type="building" color="255,230,230" fill="1" layer="-1.00" shape="199.902420,470.191004 214.451611,469.354752 215.280116,483.735234 200.731333,484.560371 199.902420,470.191004">
        <param key="building" value="yes"/>
        <param key="building:levels" value="3"/>
    </poly>
    <poly id="1080" type="building" color="255,230,230" fill="1" height="8.90" layer="-1.00" shape="218.223114,537.662120 227.957705,519.174214 240.471906,525.724313 230.736910,544.223312 218.223114,537.662120">
        <param key="building" value="yes"/>
        <param key="height" value="8.9"/>
    </poly>
    <poly id="1085" type="building" color="255,230,230" fill="1" layer="-1.00" shape="229.444380,517.254735 237.731350,501.522091 248.664987,507.240380 240.377620,522.984123 229.444380,517.254735">
        <param key="building" value="yes"/>
        <param key="building:levels" value="5"/>
    </poly>
    <poly id="1090" type="building" color="255,230,230" fill="1" layer="-1.00" shape="217.943518,565.991001 243.783766,576.414769 238.158397,590.278448 212.318205,579.854704 217.943518,565.991001">
        <param key="building" value="yes"/>
        <param key="building:levels" value="3"/>
    </poly>
    <poly id="1095" type="building" color="255,230,230" fill="1" height="31.10" layer="-1.00" shape="246.090041,575.813410 263.907157,582.997564 257.355519,599.166653 239.538822,591.971404 246.090041,575.813410">
        <param key="building" value="yes"/>
        <param key="height" value="31.1"/>
    </poly>
    <poly id="1100" type="building" color="255,230,230" fill="1" height="16.80" layer="-1.00" shape="264.784695,585.474743 289.589036,595.474573 284.678142,607.570868 259.874220,597.559944 264.784695,585.474743">
        <param key="building" value="yes"/>
        <param key="height" value="16.8"/>
    </poly>
    <poly id="1105" type="building" color="255,230,230" fill="1" layer="-1.00" shape="234.029237,542.197486 258.826380,552.196926 253.906968,564.326337 229.110245,554.315804 234.029237,542.197486">
        <param key="building" value="yes"/>
        <param key="building:levels" value="12"/>
    </poly>
    <poly id="1110" type="building" color="255,230,230" fill="1" layer="-1.00" shape="261.946935,549.520039 276.721944,555.489599 270.235343,571.493965 255.452559,565.535285 261.946935,549.520039">
        <param key="building" value="yes"/>
        <param key="building:levels" value="4"/>
    </poly>
    <poly id="1115" type="building" color="255,230,230" fill="1" layer="-1.00" shape="278.565875,555.796215 304.516160,566.268455 298.110953,582.064128 272.152922,571.602779 278.565875,555.796215">
        <param key="building" value="yes"/>
        <param key="building:levels" value="4"/>
    </poly>
    <poly id="1120" type="building" color="255,230,230" fill="1" height="32.50" layer="-1.00" shape="306.319436,568.008990 322.284814,574.452521 315.855758,590.291881 299.897485,583.859730 306.319436,568.008990">
        <param key="building" value="yes"/>
        <param key="height" value="32.5"/>
    </poly>
    <poly id="1125" type="building" color="255,230,230" fill="1" layer="-1.00" shape="191.437832,712.022935 217.017614,714.649596 215.605720,728.331906 190.026372,725.694137 191.437832,712.022935">
        <param key="building" value="yes"/>
        <param key="building:levels" value="7"/>
    </poly>
    <poly id="1130" type="building" color="255,230,230" fill="1" height="31.00" layer="-1.00" shape="194.677577,686.241039 212.339277,688.057045 211.192354,699.166977 193.530688,697.350973 194.677577,686.241039">
        <param key="building" value="yes"/>
        <param key="height" value="31.0"/>
    </poly>
    <poly id="1135" type="building" color="255,230,230" fill="1" layer="-1.00" shape="228.787673,752.706216 232.380419,739.275053 247.052820,743.182789 243.467852,756.603081 228.787673,752.706216">
        <param key="building" value="yes"/>
        <param key="building:levels" value="10"/>
    </poly>
    <poly id="1140" type="building" color="255,230,230" fill="1" height="35.30" layer="-1.00" shape="174.642062,816.991238 179.629956,798.366411 195.114443,802.479264 190.133566,821.115442 174.642062,816.991238">
        <param key="building" value="yes"/>
        <param key="height" value="35.3"/>
    </poly>
    <poly id="1145" type="building" color="255,230,230" fill="1" layer="-1.00" shape="180.891535,796.717531 184.101006,784.719893 197.607056,788.321381 194.397931,800.307898 180.891535,796.717531">
        <param key="building" value="yes"/>
        <param key="building:levels" value="12"/>
    </poly>
    <poly id="1150" type="building" color="255,230,230" fill="1" height="16.80" layer="-1.00" shape="183.031508,783.304399 186.376762,770.810638 202.724860,775.152729 199.379199,787.657596 183.031508,783.304399">
        <param key="building" value="yes"/>
        <param key="height" value="16.8"/>
    </poly>
    <poly id="1155" type="building" color="255,230,230" fill="1" layer="-1.00" shape="186.866674,768.857736 191.549608,751.335306 206.650051,755.357425 201.967444,772.868730 186.866674,768.857736">
        <param key="building" value="yes"/>
        <param key="building:levels" value="5"/>
    </poly>
    <poly id="1160" type="building" color="255,230,230" fill="1" height="30.50" layer="-1.00" shape="225.088027,812.629923 236.164584,802.743046 248.008231,815.946401 236.931676,825.833255 225.088027,812.629923">
        <param key="building" value="yes"/>
        <param key="height" value="30.5"/>
    </poly>
    <poly id="1165" type="building" color="255,230,230" fill="1" height="17.70" layer="-1.00" shape="242.937261,797.073306 265.417379,787.980571 270.638993,800.806121 248.158914,809.898835 242.937261,797.073306">
        <param key="building" value="yes"/>
        <param key="height" value="17.7"/>
    </poly>
    <poly id="1170" type="building" color="255,230,230" fill="1" height="10.40" layer="-1.00" shape="233.190721,772.847527 255.165112,763.960312 259.513340,774.631465 237.531543,783.518413 233.190721,772.847527">
        <param key="building" value="yes"/>
        <param key="height" value="10.4"/>
    </poly>
    <poly id="1175" type="building" color="255,230,230" fill="1" layer="-1.00" shape="192.447111,833.398374 206.147453,855.409032 195.182811,862.184393 181.489886,840.174011 192.447111,833.398374">
        <param key="building" value="yes"/>
        <param key="building:levels" value="4"/>
    </poly>
    <poly id="1180" type="building" color="255,230,230" fill="1" height="38.20" layer="-1.00" shape="208.294977,857.984416 216.483585,871.154171 205.199489,878.130197 197.010494,864.971572 208.294977,857.984416">
        <param key="building" value="yes"/>
        <param key="height" value="38.2"/>
    </poly>
    <poly id="1185" type="building" color="255,230,230" fill="1" height="16.20" layer="-1.00" shape="218.741981,872.865439 231.925988,894.057776 221.706314,900.379642 208.522288,879.187328 218.741981,872.865439">
        <param key="building" value="yes"/>
        <param key="height" value="16.2"/>
    </poly>
    <poly id="1190" type="building" color="255,230,230" fill="1" height="31.70" layer="-1.00" shape="231.958920,896.406496 246.669251,920.042179 234.381427,927.640925 219.671071,904.005275 231.958920,896.406496">
        <param key="building" value="yes"/>
        <param key="height" value="31.7"/>
    </poly>
    <poly id="1195" type="building" color="255,230,230" fill="1" layer="-1.00" shape="248.143733,920.926088 256.191222,933.857530 244.579910,941.045024 236.532781,928.102485 248.143733,920.926088">
        <param key="building" value="yes"/>
        <param key="building:levels" value="5"/>
    </poly>
    <poly id="1200" type="building" color="255,230,230" fill="1" height="28.10" layer="-1.00" shape="229.513241,828.777695 237.497331,841.606837 225.536273,849.005172 217.559606,836.176296 229.513241,828.777695">
        <param key="building" value="yes"/>
        <param key="height" value="28.1"/>
    </poly>
    <poly id="1205" type="building" color="255,230,230" fill="1" layer="-1.00" shape="237.756985,845.854603 250.955126,867.069710 241.609746,872.853432 228.404149,851.638097 237.756985,845.854603">
        <param key="building" value="yes"/>
        <param key="building:levels" value="7"/>
    </poly>
    <poly id="1210" type="building" color="255,230,230" fill="1" height="14.30" layer="-1.00" shape="251.365114,869.942878 265.962032,893.407914 256.449688,899.286146 241.852750,875.821134 251.365114,869.942878">
        <param key="building" value="yes"/>
        <param key="height" value="14.3"/>
    </poly>
    <poly id="1215" type="building" color="255,230,230" fill="1" layer="-1.00" shape="269.570145,893.284154 281.778943,912.908505 271.437626,919.304086 259.228810,899.679758 269.570145,893.284154">
        <param key="building" value="yes"/>
        <param key="building:levels" value="4"/>
    </poly>
    <poly id="1220" type="building" color="255,230,230" fill="1" height="13.70" layer="-1.00" shape="133.426659,898.977813 153.904103,912.737381 147.126938,922.768507 126.657327,908.998098 133.426659,898.977813">
        <param key="building" value="yes"/>
        <param key="height" value="13.7"/>
    </poly>
    <poly id="1225" type="building" color="255,230,230" fill="1" height="17.90" layer="-1.00" shape="173.129556,928.301996 184.572236,946.131387 173.501408,953.192498 162.058712,935.363129 173.129556,928.301996">
        <param key="building" value="yes"/>
        <param key="height" value="17.9"/>
    </poly>
    <poly id="1230" type="building" color="255,230,230" fill="1" layer="-1.00" shape="212.518261,978.088041 231.360811,965.757926 240.054956,978.944682 221.212054,991.285882 212.518261,978.088041">
        <param key="building" value="yes"/>
        <param key="building:levels" value="11"/>
    </poly>
    <poly id="1235" type="building" color="255,230,230" fill="1" layer="-1.00" shape="233.231167,963.940329 249.348474,953.388072 257.064648,965.095657 240.947356,975.647893 233.231167,963.940329">
        <param key="building" value="yes"/>
        <param key="building:levels" value="9"/>
    </poly>
    <poly id="1240" type="building" color="255,230,230" fill="1" layer="-1.00" shape="199.773324,955.575323 210.584233,948.494419 216.479173,957.448353 205.668271,964.529245 199.773324,955.575323">
        <param key="building" value="yes"/>
        <param key="building:levels" value="10"/>
    </poly>
    <poly id="1245" type="building" color="255,230,230" fill="1" height="29.70" layer="-1.00" shape="211.276218,944.512212 233.316530,930.086344 241.124618,941.941626 219.083954,956.378577 211.276218,944.512212">
        <param key="building" value="yes"/>
        <param key="height" value="29.7"/>
    </poly>
    <poly id="1250" type="building" color="255,230,230" fill="1" height="38.50" layer="-1.00" shape="199.160727,1001.828391 222.304740,1011.104802 217.050206,1024.135333 193.913678,1014.859191 199.160727,1001.828391">
        <param key="building" value="yes"/>
        <param key="height" value="38.5"/>
    </poly>
    <poly id="1255" type="building" color="255,230,230" fill="1" height="15.90" layer="-1.00" shape="225.306194,1011.528108 236.555013,1016.033131 230.886095,1030.095612 219.637674,1025.579486 225.306194,1011.528108">
        <param key="building" value="yes"/>
        <param key="height" value="15.9"/>
    </poly>
    <poly id="1260" type="building" color="255,230,230" fill="1" layer="-1.00" shape="251.114663,1021.060883 277.082464,1022.955459 276.062746,1036.929075 250.087571,1035.034252 251.114663,1021.060883">
        <param key="building" value="yes"/>
        <param key="building:levels" value="5"/>
    </poly>
    <poly id="1265" type="building" color="255,230,230" fill="1" height="39.30" layer="-1.00" shape="278.724999,1023.934025 292.585420,1024.944143 291.854574,1034.966540 277.994178,1033.956423 278.724999,1023.934025">
        <param key="building" value="yes"/>
        <param key="height" value="39.3"/>
    </poly>
    <poly id="1270" type="building" color="255,230,230" fill="1" height="31.00" layer="-1.00" shape="252.655144,994.888225 271.469876,996.264718 270.493733,1009.605606 251.679046,1008.229114 252.655144,994.888225">
        <param key="building" value="yes"/>
        <param key="height" value="31.0"/>
    </poly>
    <poly id="1275" type="building" color="255,230,230" fill="1" height="32.20" layer="-1.00" shape="272.760824,999.289826 299.894950,1001.268126 299.096333,1012.200593 271.955194,1010.210933 272.760824,999.289826">
        <param key="building" value="yes"/>
        <param key="height" value="32.2"/>
    </poly>
    <poly id="1280" type="building" color="255,230,230" fill="1" height="27.90" layer="-1.00" shape="287.943706,73.648186 296.738975,86.526792 283.060072,95.803432 274.264790,82.924848 287.943706,73.648186">
        <param key="building" value="yes"/>
        <param key="height" value="27.9"/>
    </poly>
    <poly id="1285" type="building" color="255,230,230" fill="1" height="10.80" layer="-1.00" shape="297.996755,88.549424 313.726890,111.596271 302.623469,119.134559 286.885876,96.087493 297.996755,88.549424">
        <param key="building" value="yes"/>
        <param key="height" value="10.8"/>
    </poly>
    <poly id="1290" type="building" color="255,230,230" fill="1" height="9.60" layer="-1.00" shape="315.692769,62.974250 323.288227,74.099234 310.531348,82.750296 302.935878,71.625330 315.692769,62.974250">
        <param key="building" value="yes"/>
        <param key="height" value="9.6"/>
    </poly>
    <poly id="1295" type="building" color="255,230,230" fill="1" layer="-1.00" shape="321.856635,78.813202 331.163191,92.432213 321.606705,98.920868 312.300511,85.290759 321.856635,78.813202">
        <param key="building" value="yes"/>
        <param key="building:levels" value="3"/>
    </poly>
    <poly id="1300" type="building" color="255,230,230" fill="1" height="38.00" layer="-1.00" shape="312.984356,45.804801 324.811334,38.680209 331.261249,49.321733 319.427216,56.434949 312.984356,45.804801">
        <param key="building" value="yes"/>
        <param key="height" value="38.0"/>
    </poly>
    <poly id="1305" type="building" color="255,230,230" fill="1" height="8.60" layer="-1.00" shape="326.028081,37.263496 341.472835,27.968296 348.642735,39.791110 333.190187,49.097154 326.028081,37.263496">
        <param key="building" value="yes"/>
        <param key="height" value="8.6"/>
    </poly>
    <poly id="1310" type="building" color="255,230,230" fill="1" layer="-1.00" shape="273.387762,30.458003 285.868257,22.943578 292.713227,34.243617 280.232746,41.758027 273.387762,30.458003">
        <param key="building" value="yes"/>
        <param key="building:levels" value="5"/>
    </poly>
    <poly id="1315" type="building" color="255,230,230" fill="1" height="29.80" layer="-1.00" shape="286.036219,19.711508 300.956474,10.732396 309.819770,25.360099 294.899535,34.339188 286.036219,19.711508">
        <param key="building" value="yes"/>
        <param key="height" value="29.8"/>
    </poly>
    <poly id="1320" type="building" color="255,230,230" fill="1" height="13.40" layer="-1.00" shape="301.352323,9.366031 315.413759,0.903333 324.347699,15.644691 310.286282,24.107366 301.352323,9.366031">
        <param key="building" value="yes"/>
        <param key="height" value="13.4"/>
    </poly>
    <poly id="1325" type="building" color="255,230,230" fill="1" layer="-1.00" shape="318.096629,1.071196 339.873105,-12.039310 348.348450,1.941254 326.571630,15.062841 318.096629,1.071196">
        <param key="building" value="yes"/>
        <param key="building:levels" value="13"/>
    </poly>
    <poly id="1330" type="building" color="255,230,230" fill="1" height="34.30" layer="-1.00" shape="343.941180,-12.537044 355.578237,-19.545565 363.065411,-7.189164 351.428367,-0.180658 343.941180,-12.537044">
        <param key="building" value="yes"/>
        <param key="height" value="34.3"/>
    </poly>
    <poly id="1335" type="building" color="255,230,230" fill="1" layer="-1.00" shape="346.108447,105.127776 353.387786,81.272754 369.333828,86.113519 362.054425,109.968523 346.108447,105.127776">
        <param key="building" value="yes"/>
        <param key="building:levels" value="10"/>
    </poly>
    <poly id="1340" type="building" color="255,230,230" fill="1" layer="-1.00" shape="354.651473,78.900774 360.944212,58.261494 371.626649,61.501540 365.326435,82.140559 354.651473,78.900774">
        <param key="building" value="yes"/>
        <param key="building:levels" value="10"/>
    </poly>
    <poly id="1345" type="building" color="255,230,230" fill="1" height="11.10" layer="-1.00" shape="360.622970,56.737563 364.613524,43.675837 375.317931,46.927751 371.334793,59.989719 360.622970,56.737563">
        <param key="building" value="yes"/>
        <param key="height" value="11.1"/>
    </poly>
    <poly id="1350" type="building" color="255,230,230" fill="1" height="27.10" layer="-1.00" shape="365.275359,41.928984 371.827482,20.441702 386.889212,25.008063 380.337035,46.495330 365.275359,41.928984">
        <param key="building" value="yes"/>
        <param key="height" value="27.1"/>
    </poly>
    <poly id="1355" type="building" color="255,230,230" fill="1" height="12.20" layer="-1.00" shape="325.031410,75.860000 328.679599,63.899384 342.568890,68.114777 338.920673,80.075385 325.031410,75.860000">
        <param key="building" value="yes"/>
        <param key="height" value="12.2"/>
    </poly>
    <poly id="1360" type="building" color="255,230,230" fill="1" layer="-1.00" shape="348.926387,141.894053 361.901635,145.822942 358.938333,155.570162 345.963480,151.630165 348.926387,141.894053">
        <param key="building" value="yes"/>
        <param key="building:levels" value="12"/>
    </poly>
    <poly id="1365" type="building" color="255,230,230" fill="1" height="26.20" layer="-1.00" shape="364.324542,144.858370 376.083183,148.423819 372.191241,161.210691 360.425185,157.645000 364.324542,144.858370">
        <param key="building" value="yes"/>
        <param key="height" value="26.2"/>
    </poly>
    <poly id="1370" type="building" color="255,230,230" fill="1" height="16.70" layer="-1.00" shape="378.579062,151.055444 391.701556,155.033848 386.922999,170.717139 373.807978,166.738995 378.579062,151.055444">
        <param key="building" value="yes"/>
        <param key="height" value="16.7"/>
    </poly>
    <poly id="1375" type="building" color="255,230,230" fill="1" height="39.50" layer="-1.00" shape="393.541473,155.907793 409.015667,160.599337 405.734559,171.381731 390.260394,166.690194 393.541473,155.907793">
        <param key="building" value="yes"/>
        <param key="height" value="39.5"/>
    </poly>
    <poly id="1380" type="building" color="255,230,230" fill="1" layer="-1.00" shape="410.944905,160.808716 425.320764,165.163044 420.500450,180.978425 406.124629,176.624108 410.944905,160.808716">
        <param key="building" value="yes"/>
        <param key="building:levels" value="10"/>
    </poly>
    <poly id="1385" type="building" color="255,230,230" fill="1" layer="-1.00" shape="367.111887,112.830718 379.224676,116.497059 376.044434,126.937941 363.931665,123.271606 367.111887,112.830718">
        <param key="building" value="yes"/>
        <param key="building:levels" value="8"/>
    </poly>
    <poly id="1390" type="building" color="255,230,230" fill="1" height="31.90" layer="-1.00" shape="381.486424,112.567533 394.771543,116.584773 389.808419,132.884934 376.523708,128.856591 381.486424,112.567533">
        <param key="building" value="yes"/>
        <param key="height" value="31.9"/>
    </poly>
    <poly id="1395" type="building" color="255,230,230" fill="1" height="12.10" layer="-1.00" shape="396.629687,117.581717 422.454885,125.402156 417.483501,141.724272 391.665812,133.904104 396.629687,117.581717">
        <param key="building" value="yes"/>
        <param key="height" value="12.1"/>
    </poly>
    <poly id="1400" type="building" color="255,230,230" fill="1" height="21.50" layer="-1.00" shape="425.932493,126.075168 450.106241,133.395268 445.644500,148.065548 421.463372,140.745215 425.932493,126.075168">
        <param key="building" value="yes"/>
        <param key="height" value="21.5"/>
    </poly>
    <poly id="1405" type="building" color="255,230,230" fill="1" layer="-1.00" shape="307.436753,258.506171 323.435017,259.999621 321.898789,276.492658 305.893133,274.998961 307.436753,258.506171">
        <param key="building" value="yes"/>
        <param key="building:levels" value="9"/>
    </poly>
    <poly id="1410" type="building" color="255,230,230" fill="1" layer="-1.00" shape="322.225910,229.885118 340.392252,231.573721 338.925586,247.323638 320.752228,245.623674 322.225910,229.885118">
        <param key="building" value="yes"/>
        <param key="building:levels" value="3"/>
    </poly>
    <poly id="1415" type="building" color="255,230,230" fill="1" height="37.40" layer="-1.00" shape="351.324677,262.426088 365.184412,258.184708 368.884519,270.202694 355.031874,274.455427 351.324677,262.426088">
        <param key="building" value="yes"/>
        <param key="height" value="37.4"/>
    </poly>
    <poly id="1420" type="building" color="255,230,230" fill="1" height="12.90" layer="-1.00" shape="343.091954,238.562490 358.945737,233.709290 362.243553,244.400889 346.389423,249.265193 343.091954,238.562490">
        <param key="building" value="yes"/>
        <param key="height" value="12.9"/>
    </poly>
    <poly id="1425" type="building" color="255,230,230" fill="1" height="39.70" layer="-1.00" shape="360.398349,231.254642 380.601336,225.067635 383.899120,235.759247 363.696164,241.946241 360.398349,231.254642">
        <param key="building" value="yes"/>
        <param key="height" value="39.7"/>
    </poly>
    <poly id="1430" type="building" color="255,230,230" fill="1" layer="-1.00" shape="300.483044,390.785224 284.952140,412.004806 275.683895,405.251947 291.214406,384.043454 300.483044,390.785224">
        <param key="building" value="yes"/>
        <param key="building:levels" value="10"/>
    </poly>
    <poly id="1435" type="building" color="255,230,230" fill="1" layer="-1.00" shape="318.606623,409.717872 308.055146,424.128334 297.638135,416.546949 308.189597,402.136468 318.606623,409.717872">
        <param key="building" value="yes"/>
        <param key="building:levels" value="12"/>
    </poly>
    <poly id="1440" type="building" color="255,230,230" fill="1" layer="-1.00" shape="310.217564,428.261907 302.803255,438.393906 290.452741,429.401419 297.867038,419.269404 310.217564,428.261907">
        <param key="building" value="yes"/>
        <param key="building:levels" value="8"/>
    </poly>
    <poly id="1445" type="building" color="255,230,230" fill="1" layer="-1.00" shape="271.585311,431.539068 259.341996,447.773191 249.157427,440.144059 261.401098,423.898801 271.585311,431.539068">
        <param key="building" value="yes"/>
        <param key="building:levels" value="11"/>
    </poly>
    <poly id="1450" type="building" color="255,230,230" fill="1" height="11.30" layer="-1.00" shape="257.854998,448.591165 244.279420,466.583075 233.441063,458.464750 247.009555,440.461452 257.854998,448.591165">
        <param key="building" value="yes"/>
        <param key="height" value="11.3"/>
    </poly>
    <poly id="1455" type="building" color="255,230,230" fill="1" height="38.20" layer="-1.00" shape="291.747955,447.179922 275.537700,468.677141 265.629514,461.246389 281.839749,439.749143 291.747955,447.179922">
        <param key="building" value="yes"/>
        <param key="height" value="38.2"/>
    </poly>
    <poly id="1460" type="building" color="255,230,230" fill="1" height="14.40" layer="-1.00" shape="277.270281,471.416645 264.037255,488.963826 250.533557,478.831262 263.758748,461.294915 277.270281,471.416645">
        <param key="building" value="yes"/>
        <param key="height" value="14.4"/>
    </poly>
    <poly id="1465" type="building" color="255,230,230" fill="1" layer="-1.00" shape="337.704574,386.726590 359.835751,385.644370 360.551602,400.043366 338.413041,401.125332 337.704574,386.726590">
        <param key="building" value="yes"/>
        <param key="building:levels" value="8"/>
    </poly>
    <poly id="1470" type="building" color="255,230,230" fill="1" height="26.00" layer="-1.00" shape="361.975132,384.915066 379.571410,384.047937 380.181759,396.485196 362.585891,397.341208 361.975132,384.915066">
        <param key="building" value="yes"/>
        <param key="height" value="26.0"/>
    </poly>
    <poly id="1475" type="building" color="255,230,230" fill="1" height="9.30" layer="-1.00" shape="319.533240,355.008349 333.138790,354.340997 333.764481,366.990155 320.158960,367.657505 319.533240,355.008349">
        <param key="building" value="yes"/>
        <param key="height" value="9.3"/>
    </poly>
    <poly id="1480" type="building" color="255,230,230" fill="1" height="10.10" layer="-1.00" shape="334.537840,356.145859 353.059185,355.231792 353.638802,366.811300 335.110428,367.714000 334.537840,356.145859">
        <param key="building" value="yes"/>
        <param key="height" value="10.1"/>
    </poly>
    <poly id="1485" type="building" color="255,230,230" fill="1" layer="-1.00" shape="354.055614,354.831302 372.442704,353.923920 372.962497,364.399936 354.575813,365.296202 354.055614,354.831302">
        <param key="building" value="yes"/>
        <param key="building:levels" value="10"/>
    </poly>
    <poly id="1490" type="building" color="255,230,230" fill="1" height="13.20" layer="-1.00" shape="325.036540,566.122340 334.314008,556.386663 344.555351,566.087335 335.277879,575.822995 325.036540,566.122340">
        <param key="building" value="yes"/>
        <param key="height" value="13.2"/>
    </poly>
    <poly id="1495" type="building" color="255,230,230" fill="1" height="18.70" layer="-1.00" shape="345.244822,544.870654 353.689564,527.329891 366.529825,533.479547 358.085051,551.020292 345.244822,544.870654">
        <param key="building" value="yes"/>
        <param key="height" value="18.7"/>
    </poly>
    <poly id="1500" type="building" color="255,230,230" fill="1" height="17.10" layer="-1.00" shape="354.762814,524.194948 361.077992,511.088834 375.112833,517.812643 368.805066,530.918992 354.762814,524.194948">
        <param key="building" value="yes"/>
        <param key="height" value="17.1"/>
    </poly>
    <poly id="1505" type="building" color="255,230,230" fill="1" height="10.80" layer="-1.00" shape="351.231328,603.483774 370.812162,598.933730 374.641371,615.306398 355.060588,619.856428 351.231328,603.483774">
        <param key="building" value="yes"/>
        <param key="height" value="10.8"/>
    </poly>
    <poly id="1510" type="building" color="255,230,230" fill="1" height="36.90" layer="-1.00" shape="327.628238,617.834593 335.476538,628.278311 322.805521,637.733245 314.957214,627.289545 327.628238,617.834593">
        <param key="building" value="yes"/>
        <param key="height" value="36.9"/>
    </poly>
    <poly id="1515" type="building" color="255,230,230" fill="1" layer="-1.00" shape="336.433861,632.371472 345.401070,644.310270 333.562451,653.147790 324.603046,641.198147 336.433861,632.371472">
        <param key="building" value="yes"/>
        <param key="building:levels" value="9"/>
    </poly>
    <poly id="1520" type="building" color="255,230,230" fill="1" height="26.10" layer="-1.00" shape="347.905847,644.672461 361.570028,662.877134 351.099013,670.681270 337.434449,652.487736 347.905847,644.672461">
        <param key="building" value="yes"/>
        <param key="height" value="26.1"/>
    </poly>
    <poly id="1525" type="building" color="255,230,230" fill="1" height="16.80" layer="-1.00" shape="363.501880,665.222816 373.252488,678.222683 363.988028,685.132686 354.237040,672.143948 363.501880,665.222816">
        <param key="building" value="yes"/>
        <param key="height" value="16.8"/>
    </poly>
    <poly id="1530" type="building" color="255,230,230" fill="1" height="37.00" layer="-1.00" shape="371.175098,628.285566 379.115528,638.865955 366.994173,647.916446 359.046298,637.335824 371.175098,628.285566">
        <param key="building" value="yes"/>
        <param key="height" value="37.0"/>
    </poly>
    <poly id="1535" type="building" color="255,230,230" fill="1" height="38.60" layer="-1.00" shape="264.218852,711.147753 280.848145,731.309738 270.480329,739.818416 253.843219,719.667325 264.218852,711.147753">
        <param key="building" value="yes"/>
        <param key="height" value="38.6"/>
    </poly>
    <poly id="1540" type="building" color="255,230,230" fill="1" layer="-1.00" shape="284.534859,730.843707 297.114398,746.085674 284.433947,756.497208 271.854402,741.255269 284.534859,730.843707">
        <param key="building" value="yes"/>
        <param key="building:levels" value="13"/>
    </poly>
    <poly id="1545" type="building" color="255,230,230" fill="1" height="18.40" layer="-1.00" shape="310.911768,780.294102 336.440113,780.449587 336.368729,793.008615 310.840440,792.853129 310.911768,780.294102">
        <param key="building" value="yes"/>
        <param key="height" value="18.4"/>
    </poly>
    <poly id="1550" type="building" color="255,230,230" fill="1" height="10.50" layer="-1.00" shape="338.951267,779.510232 354.310007,779.602759 354.231438,793.040514 338.872734,792.947986 338.951267,779.510232">
        <param key="building" value="yes"/>
        <param key="height" value="10.5"/>
    </poly>
    <poly id="1555" type="building" color="255,230,230" fill="1" height="20.70" layer="-1.00" shape="356.201493,779.599469 373.406349,779.709487 373.306144,797.341079 356.101341,797.231059 356.201493,779.599469">
        <param key="building" value="yes"/>
        <param key="height" value="20.7"/>
    </poly>
    <poly id="1560" type="building" color="255,230,230" fill="1" layer="-1.00" shape="375.448087,779.666740 402.777936,779.838470 402.694383,793.643227 375.371665,793.482860 375.448087,779.666740">
        <param key="building" value="yes"/>
        <param key="building:levels" value="6"/>
    </poly>
    <poly id="1565" type="building" color="255,230,230" fill="1" height="34.30" layer="-1.00" shape="302.325327,752.791516 315.517432,752.878013 315.449491,764.891973 302.249603,764.816338 302.325327,752.791516">
        <param key="building" value="yes"/>
        <param key="height" value="34.3"/>
    </poly>
    <poly id="1570" type="building" color="255,230,230" fill="1" height="22.30" layer="-1.00" shape="317.061910,748.790899 341.339689,748.937823 341.244948,764.856165 316.967236,764.709239 317.061910,748.790899">
        <param key="building" value="yes"/>
        <param key="height" value="22.3"/>
    </poly>
    <poly id="1575" type="building" color="255,230,230" fill="1" layer="-1.00" shape="342.913433,754.854105 366.893672,754.991156 366.836582,765.125166 342.856386,764.988114 342.913433,754.854105">
        <param key="building" value="yes"/>
        <param key="building:levels" value="10"/>
    </poly>
    <poly id="1580" type="building" color="255,230,230" fill="1" height="38.80" layer="-1.00" shape="368.530964,749.026848 388.140634,749.150844 388.045390,765.080302 368.442840,764.967668 368.530964,749.026848">
        <param key="building" value="yes"/>
        <param key="height" value="38.8"/>
    </poly>
    <poly id="1585" type="building" color="255,230,230" fill="1" height="15.00" layer="-1.00" shape="390.030181,750.093222 404.063546,750.185904 403.971988,766.004226 389.938289,765.922658 390.030181,750.093222">
        <param key="building" value="yes"/>
        <param key="height" value="15.0"/>
    </poly>
    <poly id="1590" type="building" color="255,230,230" fill="1" height="29.90" layer="-1.00" shape="271.315280,952.478148 282.691380,970.728317 270.859190,978.064112 259.490507,959.814216 271.315280,952.478148">
        <param key="building" value="yes"/>
        <param key="height" value="29.9"/>
    </poly>
    <poly id="1595" type="building" color="255,230,230" fill="1" layer="-1.00" shape="282.818441,972.267987 292.364651,987.575128 279.726189,995.417912 270.180335,980.099679 282.818441,972.267987">
        <param key="building" value="yes"/>
        <param key="building:levels" value="8"/>
    </poly>
    <poly id="1600" type="building" color="255,230,230" fill="1" layer="-1.00" shape="305.041037,945.086811 312.353985,956.825454 297.046621,966.314349 289.733657,954.575725 305.041037,945.086811">
        <param key="building" value="yes"/>
        <param key="building:levels" value="6"/>
    </poly>
    <poly id="1605" type="building" color="255,230,230" fill="1" layer="-1.00" shape="308.333691,963.243885 323.150613,987.016886 313.630168,992.916998 298.805788,969.143773 308.333691,963.243885">
        <param key="building" value="yes"/>
        <param key="building:levels" value="12"/>
    </poly>
    <poly id="1610" type="building" color="255,230,230" fill="1" layer="-1.00" shape="298.851222,914.738429 316.597035,916.023568 315.640886,929.209357 297.895114,927.924221 298.851222,914.738429">
        <param key="building" value="yes"/>
        <param key="building:levels" value="10"/>
    </poly>
    <poly id="1615" type="building" color="255,230,230" fill="1" height="34.40" layer="-1.00" shape="319.553021,913.808498 345.863446,915.714853 344.647329,932.430035 318.336981,930.523684 319.553021,913.808498">
        <param key="building" value="yes"/>
        <param key="height" value="34.4"/>
    </poly>
    <poly id="1620" type="building" color="255,230,230" fill="1" layer="-1.00" shape="345.010737,996.606763 354.837988,979.123541 369.119938,987.101832 359.299718,1004.596393 345.010737,996.606763">
        <param key="building" value="yes"/>
        <param key="building:levels" value="10"/>
    </poly>
    <poly id="1625" type="building" color="255,230,230" fill="1" height="19.60" layer="-1.00" shape="341.991010,1033.121616 357.845106,1037.736909 352.798876,1054.980011 336.944825,1050.364731 341.991010,1033.121616">
        <param key="building" value="yes"/>
        <param key="height" value="19.6"/>
    </poly>
    <poly id="1630" type="building" color="255,230,230" fill="1" layer="-1.00" shape="359.589289,1037.239131 385.943935,1044.910540 383.084293,1054.683470 356.729690,1047.012073 359.589289,1037.239131">
        <param key="building" value="yes"/>
        <param key="building:levels" value="8"/>
    </poly>
    <poly id="1635" type="building" color="255,230,230" fill="1" height="8.50" layer="-1.00" shape="388.809136,1046.508734 409.478161,1052.531908 406.113284,1064.045804 385.436488,1058.033505 388.809136,1046.508734">
        <param key="building" value="yes"/>
        <param key="height" value="8.5"/>
    </poly>
    <poly id="1640" type="building" color="255,230,230" fill="1" height="23.00" layer="-1.00" shape="352.119604,1009.762768 368.644995,1014.567505 365.567005,1025.078568 349.049081,1020.274088 352.119604,1009.762768">
        <param key="building" value="yes"/>
        <param key="height" value="23.0"/>
    </poly>
    <poly id="1645" type="building" color="255,230,230" fill="1" layer="-1.00" shape="372.351091,1015.737736 392.674030,1021.649092 389.427103,1032.755287 369.096764,1026.843692 372.351091,1015.737736">
        <param key="building" value="yes"/>
        <param key="building:levels" value="12"/>
    </poly>
    <poly id="1650" type="building" color="255,230,230" fill="1" layer="-1.00" shape="391.761427,11.197103 416.008961,14.558595 413.819761,30.306509 389.572294,26.945024 391.761427,11.197103">
        <param key="building" value="yes"/>
        <param key="building:levels" value="3"/>
    </poly>
    <poly id="1655" type="building" color="255,230,230" fill="1" height="14.30" layer="-1.00" shape="400.515094,-17.081115 424.051210,-13.821350 422.067805,0.453691 398.531747,-2.806068 400.515094,-17.081115">
        <param key="building" value="yes"/>
        <param key="height" value="14.3"/>
    </poly>
    <poly id="1660" type="building" color="255,230,230" fill="1" layer="-1.00" shape="439.841028,17.650347 462.418062,21.300887 460.052545,35.863501 437.475196,32.224083 439.841028,17.650347">
        <param key="building" value="yes"/>
        <param key="building:levels" value="9"/>
    </poly>
    <poly id="1665" type="building" color="255,230,230" fill="1" height="12.60" layer="-1.00" shape="463.929423,19.983099 477.721863,22.203987 475.486939,35.981024 461.694905,33.749027 463.929423,19.983099">
        <param key="building" value="yes"/>
        <param key="height" value="12.6"/>
    </poly>
    <poly id="1670" type="building" color="255,230,230" fill="1" layer="-1.00" shape="443.082762,-8.376173 462.667593,-5.215474 460.779936,6.425876 441.195145,3.265182 443.082762,-8.376173">
        <param key="building" value="yes"/>
        <param key="building:levels" value="9"/>
    </poly>
    <poly id="1675" type="building" color="255,230,230" fill="1" layer="-1.00" shape="465.669238,-8.997751 482.039334,-6.356553 479.438544,9.666810 463.068494,7.025618 465.669238,-8.997751">
        <param key="building" value="yes"/>
        <param key="building:levels" value="10"/>
    </poly>
    <poly id="1680" type="building" color="255,230,230" fill="1" height="27.80" layer="-1.00" shape="411.157419,204.630609 401.803199,221.072687 389.152759,213.905760 398.499140,197.474526 411.157419,204.630609">
        <param key="building" value="yes"/>
        <param key="height" value="27.8"/>
    </poly>
    <poly id="1685" type="building" color="255,230,230" fill="1" height="14.00" layer="-1.00" shape="448.622409,200.458401 437.313213,220.339548 422.016613,211.692967 433.326141,191.800677 448.622409,200.458401">
        <param key="building" value="yes"/>
        <param key="height" value="14.0"/>
    </poly>
    <poly id="1690" type="building" color="255,230,230" fill="1" height="10.20" layer="-1.00" shape="470.120329,161.025713 490.343288,156.030240 494.602090,173.140599 474.386251,178.147419 470.120329,161.025713">
        <param key="building" value="yes"/>
        <param key="height" value="10.2"/>
    </poly>
    <poly id="1695" type="building" color="255,230,230" fill="1" height="14.30" layer="-1.00" shape="491.100762,154.097466 511.669311,149.013532 515.055118,162.623239 494.486613,167.707159 491.100762,154.097466">
        <param key="building" value="yes"/>
        <param key="height" value="14.3"/>
    </poly>
    <poly id="1700" type="building" color="255,230,230" fill="1" layer="-1.00" shape="473.660988,133.640716 497.240920,127.812225 499.944553,138.673109 476.364287,144.512701 473.660988,133.640716">
        <param key="building" value="yes"/>
        <param key="building:levels" value="10"/>
    </poly>
    <poly id="1705" type="building" color="255,230,230" fill="1" layer="-1.00" shape="498.790811,127.786375 515.769736,123.594421 518.729122,135.487509 501.757295,139.690817 498.790811,127.786375">
        <param key="building" value="yes"/>
        <param key="building:levels" value="6"/>
    </poly>
    <poly id="1710" type="building" color="255,230,230" fill="1" layer="-1.00" shape="517.782063,119.111387 539.394469,113.773312 543.114838,128.729410 521.502483,134.067470 517.782063,119.111387">
        <param key="building" value="yes"/>
        <param key="building:levels" value="9"/>
    </poly>
    <poly id="1715" type="building" color="255,230,230" fill="1" height="24.20" layer="-1.00" shape="483.481396,188.065731 497.326956,197.564981 490.767567,207.057904 476.929460,197.558919 483.481396,188.065731">
        <param key="building" value="yes"/>
        <param key="height" value="24.2"/>
    </poly>
    <poly id="1720" type="building" color="255,230,230" fill="1" layer="-1.00" shape="389.663576,263.267350 388.920109,288.309608 376.786214,287.946979 377.529627,262.904720 389.663576,263.267350">
        <param key="building" value="yes"/>
        <param key="building:levels" value="13"/>
    </poly>
    <poly id="1725" type="building" color="255,230,230" fill="1" height="17.20" layer="-1.00" shape="425.221560,263.759638 424.524954,287.179055 407.108879,286.661344 407.805787,263.230812 425.221560,263.759638">
        <param key="building" value="yes"/>
        <param key="height" value="17.2"/>
    </poly>
    <poly id="1730" type="building" color="255,230,230" fill="1" layer="-1.00" shape="419.483529,289.835906 419.064163,303.885284 407.116264,303.528831 407.535600,289.479452 419.483529,289.835906">
        <param key="building" value="yes"/>
        <param key="building:levels" value="3"/>
    </poly>
    <poly id="1735" type="building" color="255,230,230" fill="1" layer="-1.00" shape="387.160279,311.904743 390.652047,331.904332 375.588295,334.525330 372.089412,314.514389 387.160279,311.904743">
        <param key="building" value="yes"/>
        <param key="building:levels" value="11"/>
    </poly>
    <poly id="1740" type="building" color="255,230,230" fill="1" height="13.60" layer="-1.00" shape="390.891847,332.969362 395.521470,359.449177 383.574217,361.518287 378.951981,335.038733 390.891847,332.969362">
        <param key="building" value="yes"/>
        <param key="height" value="13.6"/>
    </poly>
    <poly id="1745" type="building" color="255,230,230" fill="1" layer="-1.00" shape="417.684912,305.263144 419.840586,317.585379 409.863384,319.308888 407.707690,306.986658 417.684912,305.263144">
        <param key="building" value="yes"/>
        <param key="building:levels" value="4"/>
    </poly>
    <poly id="1750" type="building" color="255,230,230" fill="1" height="30.50" layer="-1.00" shape="423.001756,320.139222 427.687005,346.954722 415.492374,349.071096 410.807071,322.255608 423.001756,320.139222">
        <param key="building" value="yes"/>
        <param key="height" value="30.5"/>
    </poly>
    <poly id="1755" type="building" color="255,230,230" fill="1" height="10.00" layer="-1.00" shape="430.088406,243.228336 447.063711,241.572842 448.316625,254.387717 431.348795,256.043456 430.088406,243.228336">
        <param key="building" value="yes"/>
        <param key="height" value="10.0"/>
    </poly>
    <poly id="1760" type="building" color="255,230,230" fill="1" height="12.80" layer="-1.00" shape="448.232245,242.479903 474.046335,239.964044 475.294736,252.689767 449.480702,255.205620 448.232245,242.479903">
        <param key="building" value="yes"/>
        <param key="height" value="12.8"/>
    </poly>
    <poly id="1765" type="building" color="255,230,230" fill="1" layer="-1.00" shape="476.602140,237.702221 497.634607,235.649017 499.322111,252.817702 478.289705,254.870898 476.602140,237.702221">
        <param key="building" value="yes"/>
        <param key="building:levels" value="12"/>
    </poly>
    <poly id="1770" type="building" color="255,230,230" fill="1" height="23.80" layer="-1.00" shape="454.138541,212.726547 468.177468,211.361967 469.526588,225.081296 455.487321,226.456985 454.138541,212.726547">
        <param key="building" value="yes"/>
        <param key="height" value="23.8"/>
    </poly>
    <poly id="1775" type="building" color="255,230,230" fill="1" height="14.60" layer="-1.00" shape="391.520847,418.973336 387.617862,443.853949 373.113086,441.587063 377.016009,416.706442 391.520847,418.973336">
        <param key="building" value="yes"/>
        <param key="height" value="14.6"/>
    </poly>
    <poly id="1780" type="building" color="255,230,230" fill="1" height="19.90" layer="-1.00" shape="387.268094,445.622396 384.569739,462.788507 371.953973,460.818657 374.644853,443.652292 387.268094,445.622396">
        <param key="building" value="yes"/>
        <param key="height" value="19.9"/>
    </poly>
    <poly id="1785" type="building" color="255,230,230" fill="1" layer="-1.00" shape="384.504356,466.068527 380.212907,493.428365 365.456471,491.119668 369.747850,463.759821 384.504356,466.068527">
        <param key="building" value="yes"/>
        <param key="building:levels" value="7"/>
    </poly>
    <poly id="1790" type="building" color="255,230,230" fill="1" height="8.80" layer="-1.00" shape="430.772945,407.884966 427.001898,431.935529 410.978188,429.439551 414.749168,405.388979 430.772945,407.884966">
        <param key="building" value="yes"/>
        <param key="height" value="8.8"/>
    </poly>
    <poly id="1795" type="building" color="255,230,230" fill="1" layer="-1.00" shape="422.492388,435.166530 419.499924,454.214206 407.239699,452.300716 410.232122,433.253035 422.492388,435.166530">
        <param key="building" value="yes"/>
        <param key="building:levels" value="9"/>
    </poly>
    <poly id="1800" type="building" color="255,230,230" fill="1" layer="-1.00" shape="415.690807,456.990293 411.748647,482.147735 401.644472,480.562514 405.594025,455.405316 415.690807,456.990293">
        <param key="building" value="yes"/>
        <param key="building:levels" value="8"/>
    </poly>
    <poly id="1805" type="building" color="255,230,230" fill="1" height="18.20" layer="-1.00" shape="447.767908,379.672033 462.225865,393.764632 454.044880,402.101659 439.586927,388.009081 447.767908,379.672033">
        <param key="building" value="yes"/>
        <param key="height" value="18.2"/>
    </poly>
    <poly id="1810" type="building" color="255,230,230" fill="1" height="8.20" layer="-1.00" shape="451.843327,443.728591 457.484806,456.690790 441.238183,463.722354 435.596676,450.760172 451.843327,443.728591">
        <param key="building" value="yes"/>
        <param key="height" value="8.2"/>
    </poly>
    <poly id="1815" type="building" color="255,230,230" fill="1" layer="-1.00" shape="470.657091,407.699456 475.828574,419.577783 465.808855,423.903279 460.636983,412.036075 470.657091,407.699456">
        <param key="building" value="yes"/>
        <param key="building:levels" value="8"/>
    </poly>
    <poly id="1820" type="building" color="255,230,230" fill="1" height="10.50" layer="-1.00" shape="411.996280,525.581419 413.473440,538.147917 398.656500,539.864763 397.179309,527.298270 411.996280,525.581419">
        <param key="building" value="yes"/>
        <param key="height" value="10.5"/>
    </poly>
    <poly id="1825" type="building" color="255,230,230" fill="1" height="30.50" layer="-1.00" shape="413.032436,541.081547 414.745551,555.714303 401.565845,557.241313 399.852696,542.608561 413.032436,541.081547">
        <param key="building" value="yes"/>
        <param key="height" value="30.5"/>
    </poly>
    <poly id="1830" type="building" color="255,230,230" fill="1" layer="-1.00" shape="408.336635,501.937913 428.045171,492.485694 435.404308,507.741880 415.695808,517.194073 408.336635,501.937913">
        <param key="building" value="yes"/>
        <param key="building:levels" value="8"/>
    </poly>
    <poly id="1835" type="building" color="255,230,230" fill="1" layer="-1.00" shape="430.959321,490.858949 444.310395,484.453368 450.047535,496.339536 436.696481,502.745103 430.959321,490.858949">
        <param key="building" value="yes"/>
        <param key="building:levels" value="8"/>
    </poly>
    <poly id="1840" type="building" color="255,230,230" fill="1" height="25.00" layer="-1.00" shape="446.935418,484.341210 464.153949,476.085035 470.635852,489.520511 453.417349,497.776665 446.935418,484.341210">
        <param key="building" value="yes"/>
        <param key="height" value="25.0"/>
    </poly>
    <poly id="1845" type="building" color="255,230,230" fill="1" layer="-1.00" shape="419.333759,464.934240 436.711492,456.594316 442.719754,469.057008 425.349486,477.397162 419.333759,464.934240">
        <param key="building" value="yes"/>
        <param key="building:levels" value="5"/>
    </poly>
    <poly id="1850" type="building" color="255,230,230" fill="1" height="17.30" layer="-1.00" shape="413.491156,627.480406 412.204053,641.867831 399.627290,640.744793 400.914362,626.357365 413.491156,627.480406">
        <param key="building" value="yes"/>
        <param key="height" value="17.3"/>
    </poly>
    <poly id="1855" type="building" color="255,230,230" fill="1" height="11.70" layer="-1.00" shape="414.074062,645.168305 411.916104,669.306394 397.200948,668.000326 399.359218,643.851119 414.074062,645.168305">
        <param key="building" value="yes"/>
        <param key="height" value="11.7"/>
    </poly>
    <poly id="1860" type="building" color="255,230,230" fill="1" height="26.40" layer="-1.00" shape="432.268256,582.537901 450.705333,602.082371 438.395713,613.629787 419.951199,594.085107 432.268256,582.537901">
        <param key="building" value="yes"/>
        <param key="height" value="26.4"/>
    </poly>
    <poly id="1865" type="building" color="255,230,230" fill="1" height="37.10" layer="-1.00" shape="430.283952,628.344443 443.194572,645.255648 434.178042,652.095984 421.267041,635.195913 430.283952,628.344443">
        <param key="building" value="yes"/>
        <param key="height" value="37.1"/>
    </poly>
    <poly id="1870" type="building" color="255,230,230" fill="1" height="20.30" layer="-1.00" shape="451.418008,611.908441 465.940990,630.921037 456.206194,638.304663 441.690267,619.303454 451.418008,611.908441">
        <param key="building" value="yes"/>
        <param key="height" value="20.3"/>
    </poly>
    <poly id="1875" type="building" color="255,230,230" fill="1" height="35.90" layer="-1.00" shape="416.243234,695.687103 424.977966,716.318896 409.720676,722.738397 400.985902,702.106628 416.243234,695.687103">
        <param key="building" value="yes"/>
        <param key="height" value="35.9"/>
    </poly>
    <poly id="1880" type="building" color="255,230,230" fill="1" layer="-1.00" shape="429.869484,757.605370 435.512512,731.025247 449.132077,733.907939 443.489359,760.476936 429.869484,757.605370">
        <param key="building" value="yes"/>
        <param key="building:levels" value="8"/>
    </poly>
    <poly id="1885" type="building" color="255,230,230" fill="1" height="9.90" layer="-1.00" shape="441.356020,715.333244 456.690277,692.204913 465.432435,697.972471 450.098154,721.100779 441.356020,715.333244">
        <param key="building" value="yes"/>
        <param key="height" value="9.9"/>
    </poly>
    <poly id="1890" type="building" color="255,230,230" fill="1" layer="-1.00" shape="436.525543,784.920997 457.550558,791.901961 452.558420,806.854825 431.533830,799.862764 436.525543,784.920997">
        <param key="building" value="yes"/>
        <param key="building:levels" value="3"/>
    </poly>
    <poly id="1895" type="building" color="255,230,230" fill="1" layer="-1.00" shape="460.946631,792.995077 472.869309,796.955736 469.450790,807.177169 457.528132,803.216517 460.946631,792.995077">
        <param key="building" value="yes"/>
        <param key="building:levels" value="3"/>
    </poly>
    <poly id="1900" type="building" color="255,230,230" fill="1" layer="-1.00" shape="458.689006,760.430885 472.614746,765.059598 467.266898,781.068621 453.340822,776.451034 458.689006,760.430885">
        <param key="building" value="yes"/>
        <param key="building:levels" value="6"/>
    </poly>
    <poly id="1905" type="building" color="255,230,230" fill="1" layer="-1.00" shape="473.383801,768.768179 494.305827,775.712441 489.694165,789.532058 468.765121,782.576449 473.383801,768.768179">
        <param key="building" value="yes"/>
        <param key="building:levels" value="7"/>
    </poly>
    <poly id="1910" type="building" color="255,230,230" fill="1" height="20.60" layer="-1.00" shape="386.319166,992.685809 395.972726,1009.888192 386.260018,1015.303308 376.613878,998.101192 386.319166,992.685809">
        <param key="building" value="yes"/>
        <param key="height" value="20.6"/>
    </poly>
    <poly id="1915" type="building" color="255,230,230" fill="1" height="21.30" layer="-1.00" shape="392.300090,949.372128 404.440829,971.008325 394.272460,976.686292 382.132072,955.039003 392.300090,949.372128">
        <param key="building" value="yes"/>
        <param key="height" value="21.3"/>
    </poly>
    <poly id="1920" type="building" color="255,230,230" fill="1" layer="-1.00" shape="404.846038,972.468327 412.511471,986.121518 401.455375,992.292604 393.790299,978.628313 404.846038,972.468327">
        <param key="building" value="yes"/>
        <param key="building:levels" value="6"/>
    </poly>
    <poly id="1925" type="building" color="255,230,230" fill="1" layer="-1.00" shape="418.071856,986.842217 429.382887,1007.015353 415.147746,1014.948889 403.836685,994.775782 418.071856,986.842217">
        <param key="building" value="yes"/>
        <param key="building:levels" value="6"/>
    </poly>
    <poly id="1930" type="building" color="255,230,230" fill="1" layer="-1.00" shape="404.918267,938.814113 425.325121,934.247539 427.904089,945.705049 407.497272,950.271613 404.918267,938.814113">
        <param key="building" value="yes"/>
        <param key="building:levels" value="8"/>
    </poly>
    <poly id="1935" type="building" color="255,230,230" fill="1" layer="-1.00" shape="381.339275,912.321327 404.747066,907.087682 408.570622,924.061024 385.169960,929.306015 381.339275,912.321327">
        <param key="building" value="yes"/>
        <param key="building:levels" value="4"/>
    </poly>
    <poly id="1940" type="building" color="255,230,230" fill="1" height="23.20" layer="-1.00" shape="407.671114,908.487586 421.145835,905.468509 424.580900,920.704269 411.106213,923.723337 407.671114,908.487586">
        <param key="building" value="yes"/>
        <param key="height" value="23.2"/>
    </poly>
    <poly id="1945" type="building" color="255,230,230" fill="1" height="25.50" layer="-1.00" shape="444.112745,1025.600989 451.471741,1000.914307 468.613277,1005.995923 461.254209,1030.682585 444.112745,1025.600989">
        <param key="building" value="yes"/>
        <param key="height" value="25.5"/>
    </poly>
    <poly id="1950" type="building" color="255,230,230" fill="1" height="21.40" layer="-1.00" shape="421.072172,987.521490 418.971237,967.590765 432.967424,966.113512 435.075377,986.055607 421.072172,987.521490">
        <param key="building" value="yes"/>
        <param key="height" value="21.4"/>
    </poly>
    <poly id="1955" type="building" color="255,230,230" fill="1" height="33.50" layer="-1.00" shape="450.114539,1052.872452 466.055242,1050.247823 468.656257,1065.922921 452.708157,1068.547292 450.114539,1052.872452">
        <param key="building" value="yes"/>
        <param key="height" value="33.5"/>
    </poly>
    <poly id="1960" type="building" color="255,230,230" fill="1" layer="-1.00" shape="534.262643,-3.980237 553.211405,-4.278565 553.468481,11.796241 534.519772,12.094566 534.262643,-3.980237">
        <param key="building" value="yes"/>
        <param key="building:levels" value="7"/>
    </poly>
    <poly id="1965" type="building" color="255,230,230" fill="1" height="32.00" layer="-1.00" shape="563.097717,26.661492 585.095525,33.586415 581.188602,45.916500 559.197905,39.002955 563.097717,26.661492">
        <param key="building" value="yes"/>
        <param key="height" value="32.0"/>
    </poly>
    <poly id="1970" type="building" color="255,230,230" fill="1" layer="-1.00" shape="570.899931,-0.758375 584.850593,3.626559 580.651565,16.892558 566.708373,12.507883 570.899931,-0.758375">
        <param key="building" value="yes"/>
        <param key="building:levels" value="3"/>
    </poly>
    <poly id="1975" type="building" color="255,230,230" fill="1" height="37.00" layer="-1.00" shape="585.204024,9.290520 609.044455,16.789221 605.911423,26.697532 582.071405,19.187729 585.204024,9.290520">
        <param key="building" value="yes"/>
        <param key="height" value="37.0"/>
    </poly>
    <poly id="1980" type="building" color="255,230,230" fill="1" height="10.50" layer="-1.00" shape="567.046346,158.116187 555.209619,171.515113 545.595909,163.070173 557.432627,149.671227 567.046346,158.116187">
        <param key="building" value="yes"/>
        <param key="height" value="10.5"/>
    </poly>
    <poly id="1985" type="building" color="255,230,230" fill="1" height="37.00" layer="-1.00" shape="518.743803,174.974736 515.245527,186.895782 497.973556,181.854305 501.471798,169.933249 518.743803,174.974736">
        <param key="building" value="yes"/>
        <param key="height" value="37.0"/>
    </poly>
    <poly id="1990" type="building" color="255,230,230" fill="1" height="26.40" layer="-1.00" shape="547.858507,181.960491 541.223514,204.568567 526.215907,200.181599 532.850470,177.584621 547.858507,181.960491">
        <param key="building" value="yes"/>
        <param key="height" value="26.4"/>
    </poly>
    <poly id="1995" type="building" color="255,230,230" fill="1" layer="-1.00" shape="539.223809,206.014575 533.396282,225.868232 519.553970,221.820814 525.381451,201.967144 539.223809,206.014575">
        <param key="building" value="yes"/>
        <param key="building:levels" value="3"/>
    </poly>
    <poly id="2000" type="building" color="255,230,230" fill="1" height="37.00" layer="-1.00" shape="584.039231,108.496775 590.852549,95.886022 605.190115,103.599614 598.376772,116.210351 584.039231,108.496775">
        <param key="building" value="yes"/>
        <param key="height" value="37.0"/>
    </poly>
    <poly id="2005" type="building" color="255,230,230" fill="1" layer="-1.00" shape="592.464681,94.894310 599.071181,82.677160 608.068721,87.518861 601.462206,99.736002 592.464681,94.894310">
        <param key="building" value="yes"/>
        <param key="building:levels" value="13"/>
    </poly>
    <poly id="2010" type="building" color="255,230,230" fill="1" layer="-1.00" shape="600.685001,80.083339 608.641639,65.363656 623.645005,73.433441 615.680898,88.152854 600.685001,80.083339">
        <param key="building" value="yes"/>
        <param key="building:levels" value="7"/>
    </poly>
    <poly id="2015" type="building" color="255,230,230" fill="1" layer="-1.00" shape="610.382385,62.095405 618.235643,47.572532 633.370707,55.713520 625.517419,70.236374 610.382385,62.095405">
        <param key="building" value="yes"/>
        <param key="building:levels" value="5"/>
    </poly>
    <poly id="2020" type="building" color="255,230,230" fill="1" layer="-1.00" shape="556.899748,96.792939 567.039299,78.052085 581.194327,85.659346 571.054366,104.411290 556.899748,96.792939">
        <param key="building" value="yes"/>
        <param key="building:levels" value="10"/>
    </poly>
    <poly id="2025" type="building" color="255,230,230" fill="1" layer="-1.00" shape="567.263444,76.034651 578.102477,55.982164 593.098841,64.040503 582.252328,84.092713 567.263444,76.034651">
        <param key="building" value="yes"/>
        <param key="building:levels" value="6"/>
    </poly>
    <poly id="2030" type="building" color="255,230,230" fill="1" height="12.60" layer="-1.00" shape="581.879885,56.821104 589.685454,42.385603 601.704586,48.841935 593.898993,63.277421 581.879885,56.821104">
        <param key="building" value="yes"/>
        <param key="height" value="12.6"/>
    </poly>
    <poly id="2035" type="building" color="255,230,230" fill="1" layer="-1.00" shape="528.250810,240.048201 549.560026,244.390898 547.297383,255.441077 525.980769,251.098138 528.250810,240.048201">
        <param key="building" value="yes"/>
        <param key="building:levels" value="10"/>
    </poly>
    <poly id="2040" type="building" color="255,230,230" fill="1" height="9.20" layer="-1.00" shape="552.744481,244.920633 570.348159,248.504777 567.784038,260.991227 550.187836,257.407340 552.744481,244.920633">
        <param key="building" value="yes"/>
        <param key="height" value="9.2"/>
    </poly>
    <poly id="2045" type="building" color="255,230,230" fill="1" layer="-1.00" shape="572.986200,249.338831 595.967166,254.016007 592.724540,269.850886 569.744010,265.162609 572.986200,249.338831">
        <param key="building" value="yes"/>
        <param key="building:levels" value="12"/>
    </poly>
    <poly id="2050" type="building" color="255,230,230" fill="1" layer="-1.00" shape="545.500080,210.942828 559.501734,213.794033 556.055263,230.601185 542.053650,227.749986 545.500080,210.942828">
        <param key="building" value="yes"/>
        <param key="building:levels" value="4"/>
    </poly>
    <poly id="2055" type="building" color="255,230,230" fill="1" layer="-1.00" shape="559.512629,219.235093 575.962663,222.580235 573.709269,233.575087 557.259639,230.218837 559.512629,219.235093">
        <param key="building" value="yes"/>
        <param key="building:levels" value="11"/>
    </poly>
    <poly id="2060" type="building" color="255,230,230" fill="1" height="29.50" layer="-1.00" shape="578.160498,225.213071 594.114726,228.463731 592.074544,238.431006 576.120716,235.169237 578.160498,225.213071">
        <param key="building" value="yes"/>
        <param key="height" value="29.5"/>
    </poly>
    <poly id="2065" type="building" color="255,230,230" fill="1" layer="-1.00" shape="598.269741,221.604939 616.753453,225.374549 613.484710,241.319805 595.001049,237.550204 598.269741,221.604939">
        <param key="building" value="yes"/>
        <param key="building:levels" value="4"/>
    </poly>
    <poly id="2070" type="building" color="255,230,230" fill="1" layer="-1.00" shape="542.987839,358.046478 532.204749,372.237391 520.961959,363.748893 531.745407,349.546845 542.987839,358.046478">
        <param key="building" value="yes"/>
        <param key="building:levels" value="10"/>
    </poly>
    <poly id="2075" type="building" color="255,230,230" fill="1" height="11.80" layer="-1.00" shape="530.772719,373.190658 517.948250,390.072333 504.490092,379.918438 517.314912,363.025619 530.772719,373.190658">
        <param key="building" value="yes"/>
        <param key="height" value="11.8"/>
    </poly>
    <poly id="2080" type="building" color="255,230,230" fill="1" layer="-1.00" shape="516.937932,391.551567 507.113183,404.484065 495.717950,395.879234 505.542684,382.946716 516.937932,391.551567">
        <param key="building" value="yes"/>
        <param key="building:levels" value="6"/>
    </poly>
    <poly id="2085" type="building" color="255,230,230" fill="1" height="31.20" layer="-1.00" shape="506.459122,406.442561 496.197717,419.961227 482.500099,409.621322 492.768924,396.102882 506.459122,406.442561">
        <param key="building" value="yes"/>
        <param key="height" value="31.2"/>
    </poly>
    <poly id="2090" type="building" color="255,230,230" fill="1" layer="-1.00" shape="494.228919,421.819951 479.737092,440.904330 471.486634,434.674858 485.978074,415.601572 494.228919,421.819951">
        <param key="building" value="yes"/>
        <param key="building:levels" value="10"/>
    </poly>
    <poly id="2095" type="building" color="255,230,230" fill="1" height="23.90" layer="-1.00" shape="566.504507,373.589565 555.487775,388.084122 545.486805,380.538496 556.503896,366.032807 566.504507,373.589565">
        <param key="building" value="yes"/>
        <param key="height" value="23.9"/>
    </poly>
    <poly id="2100" type="building" color="255,230,230" fill="1" height="22.10" layer="-1.00" shape="557.118330,390.976056 542.158633,410.678772 529.165806,400.863098 544.125479,381.160349 557.118330,390.976056">
        <param key="building" value="yes"/>
        <param key="height" value="22.1"/>
    </poly>
    <poly id="2105" type="building" color="255,230,230" fill="1" layer="-1.00" shape="541.704097,414.235007 529.985943,429.662900 516.266837,419.299935 527.984970,403.872015 541.704097,414.235007">
        <param key="building" value="yes"/>
        <param key="building:levels" value="10"/>
    </poly>
    <poly id="2110" type="building" color="255,230,230" fill="1" height="18.40" layer="-1.00" shape="528.563630,430.327213 518.232277,443.932500 504.244308,433.371391 514.568205,419.765828 528.563630,430.327213">
        <param key="building" value="yes"/>
        <param key="height" value="18.4"/>
    </poly>
    <poly id="2115" type="building" color="255,230,230" fill="1" layer="-1.00" shape="517.420490,446.152727 503.404021,464.607693 489.053116,453.767404 503.069559,435.312404 517.420490,446.152727">
        <param key="building" value="yes"/>
        <param key="building:levels" value="10"/>
    </poly>
    <poly id="2120" type="building" color="255,230,230" fill="1" layer="-1.00" shape="601.703700,356.369200 620.880592,357.447350 620.168207,370.007120 600.991357,368.928971 601.703700,356.369200">
        <param key="building" value="yes"/>
        <param key="building:levels" value="4"/>
    </poly>
    <poly id="2125" type="building" color="255,230,230" fill="1" layer="-1.00" shape="624.508620,358.514962 638.407872,359.304603 637.621633,373.174780 623.722041,372.396254 624.508620,358.514962">
        <param key="building" value="yes"/>
        <param key="building:levels" value="11"/>
    </poly>
    <poly id="2130" type="building" color="255,230,230" fill="1" height="33.70" layer="-1.00" shape="583.628571,327.145534 604.685657,328.342409 603.915154,341.968339 582.850680,340.771215 583.628571,327.145534">
        <param key="building" value="yes"/>
        <param key="height" value="33.7"/>
    </poly>
    <poly id="2135" type="building" color="255,230,230" fill="1" height="12.40" layer="-1.00" shape="575.056242,388.808112 583.231526,404.147545 572.003105,410.090061 563.827803,394.750645 575.056242,388.808112">
        <param key="building" value="yes"/>
        <param key="height" value="12.4"/>
    </poly>
    <poly id="2140" type="building" color="255,230,230" fill="1" layer="-1.00" shape="584.151645,407.349410 594.939768,427.594261 583.915576,433.443478 573.120362,413.187284 584.151645,407.349410">
        <param key="building" value="yes"/>
        <param key="building:levels" value="6"/>
    </poly>
    <poly id="2145" type="building" color="255,230,230" fill="1" layer="-1.00" shape="596.510663,428.492620 602.493118,439.719625 589.043096,446.844732 583.053186,435.617492 596.510663,428.492620">
        <param key="building" value="yes"/>
        <param key="building:levels" value="5"/>
    </poly>
    <poly id="2150" type="building" color="255,230,230" fill="1" layer="-1.00" shape="604.457413,441.321025 612.050987,455.572855 601.414025,461.201395 593.820061,446.960693 604.457413,441.321025">
        <param key="building" value="yes"/>
        <param key="building:levels" value="5"/>
    </poly>
    <poly id="2155" type="building" color="255,230,230" fill="1" height="35.70" layer="-1.00" shape="594.983514,366.657688 604.874817,385.225755 592.084139,392.005848 582.185745,373.426440 594.983514,366.657688">
        <param key="building" value="yes"/>
        <param key="height" value="35.7"/>
    </poly>
    <poly id="2160" type="building" color="255,230,230" fill="1" height="31.50" layer="-1.00" shape="607.359279,385.309217 615.555680,400.682788 600.665361,408.560571 592.476000,393.198385 607.359279,385.309217">
        <param key="building" value="yes"/>
        <param key="height" value="31.5"/>
    </poly>
    <poly id="2165" type="building" color="255,230,230" fill="1" height="31.20" layer="-1.00" shape="616.534601,403.463841 624.710126,418.792223 611.214275,425.949121 603.039101,410.609645 616.534601,403.463841">
        <param key="building" value="yes"/>
        <param key="height" value="31.2"/>
    </poly>
    <poly id="2170" type="building" color="255,230,230" fill="1" height="10.30" layer="-1.00" shape="620.966011,424.062628 626.745033,434.915662 617.412073,439.853659 611.625228,429.011498 620.966011,424.062628">
        <param key="building" value="yes"/>
        <param key="height" value="10.3"/>
    </poly>
    <poly id="2175" type="building" color="255,230,230" fill="1" height="23.60" layer="-1.00" shape="633.083710,435.095251 638.813614,445.857640 625.947515,452.668497 620.217222,441.917235 633.083710,435.095251">
        <param key="building" value="yes"/>
        <param key="height" value="23.6"/>
    </poly>
    <poly id="2180" type="building" color="255,230,230" fill="1" height="14.20" layer="-1.00" shape="492.645498,504.912592 502.332821,518.689382 491.443340,526.301218 481.756380,512.513332 492.645498,504.912592">
        <param key="building" value="yes"/>
        <param key="height" value="14.2"/>
    </poly>
    <poly id="2185" type="building" color="255,230,230" fill="1" height="20.40" layer="-1.00" shape="501.962173,520.635142 515.600792,540.040957 503.216480,548.704064 489.570780,529.286915 501.962173,520.635142">
        <param key="building" value="yes"/>
        <param key="height" value="20.4"/>
    </poly>
    <poly id="2190" type="building" color="255,230,230" fill="1" height="8.90" layer="-1.00" shape="518.614568,542.100364 530.078477,558.406877 517.381746,567.281984 505.917823,550.975497 518.614568,542.100364">
        <param key="building" value="yes"/>
        <param key="height" value="8.9"/>
    </poly>
    <poly id="2195" type="building" color="255,230,230" fill="1" layer="-1.00" shape="499.895088,466.648352 515.175248,488.401263 503.981071,496.214244 488.700520,474.472477 499.895088,466.648352">
        <param key="building" value="yes"/>
        <param key="building:levels" value="10"/>
    </poly>
    <poly id="2200" type="building" color="255,230,230" fill="1" height="8.10" layer="-1.00" shape="517.220403,488.703586 526.715821,502.206947 512.615992,512.058561 503.120560,498.555224 517.220403,488.703586">
        <param key="building" value="yes"/>
        <param key="height" value="8.1"/>
    </poly>
    <poly id="2205" type="building" color="255,230,230" fill="1" height="11.10" layer="-1.00" shape="528.980156,504.630607 543.698596,525.585913 530.872337,534.545655 516.146440,513.590133 528.980156,504.630607">
        <param key="building" value="yes"/>
        <param key="height" value="11.1"/>
    </poly>
    <poly id="2210" type="building" color="255,230,230" fill="1" height="13.40" layer="-1.00" shape="546.682112,531.872262 560.974406,517.621232 570.759488,527.373759 556.467190,541.624765 546.682112,531.872262">
        <param key="building" value="yes"/>
        <param key="height" value="13.4"/>
    </poly>
    <poly id="2215" type="building" color="255,230,230" fill="1" layer="-1.00" shape="563.037037,517.846276 574.833146,506.081582 583.191354,514.417683 571.395243,526.182360 563.037037,517.846276">
        <param key="building" value="yes"/>
        <param key="building:levels" value="9"/>
    </poly>
    <poly id="2220" type="building" color="255,230,230" fill="1" height="13.40" layer="-1.00" shape="580.078408,496.466737 592.406201,474.862145 601.504221,480.018785 589.176403,501.623359 580.078408,496.466737">
        <param key="building" value="yes"/>
        <param key="height" value="13.4"/>
    </poly>
    <poly id="2225" type="building" color="255,230,230" fill="1" layer="-1.00" shape="563.620709,574.297821 578.129540,573.772680 578.532791,584.823390 564.023988,585.348529 563.620709,574.297821">
        <param key="building" value="yes"/>
        <param key="building:levels" value="9"/>
    </poly>
    <poly id="2230" type="building" color="255,230,230" fill="1" layer="-1.00" shape="588.017777,572.691816 613.035229,571.017748 613.864084,583.362274 588.846686,585.036337 588.017777,572.691816">
        <param key="building" value="yes"/>
        <param key="building:levels" value="9"/>
    </poly>
    <poly id="2235" type="building" color="255,230,230" fill="1" height="30.20" layer="-1.00" shape="587.931663,547.988816 607.762054,546.663407 608.453597,556.889344 588.623241,558.214750 587.931663,547.988816">
        <param key="building" value="yes"/>
        <param key="height" value="30.2"/>
    </poly>
    <poly id="2240" type="building" color="255,230,230" fill="1" height="29.20" layer="-1.00" shape="481.533911,679.720963 492.528646,686.042618 485.856459,697.578948 474.862114,691.246192 481.533911,679.720963">
        <param key="building" value="yes"/>
        <param key="height" value="29.2"/>
    </poly>
    <poly id="2245" type="building" color="255,230,230" fill="1" height="23.20" layer="-1.00" shape="493.113992,656.633564 505.394739,663.688244 499.718669,673.500075 487.445750,666.434543 493.113992,656.633564">
        <param key="building" value="yes"/>
        <param key="height" value="23.2"/>
    </poly>
    <poly id="2250" type="building" color="255,230,230" fill="1" layer="-1.00" shape="508.406686,664.913126 521.731642,672.581468 515.723743,682.960702 502.398805,675.292373 508.406686,664.913126">
        <param key="building" value="yes"/>
        <param key="building:levels" value="6"/>
    </poly>
    <poly id="2255" type="building" color="255,230,230" fill="1" height="16.20" layer="-1.00" shape="514.059225,697.713737 533.884372,707.614235 528.465528,718.413780 508.640412,708.513300 514.059225,697.713737">
        <param key="building" value="yes"/>
        <param key="height" value="16.2"/>
    </poly>
    <poly id="2260" type="building" color="255,230,230" fill="1" height="13.00" layer="-1.00" shape="535.408673,708.789171 547.368434,714.753933 541.103653,727.238486 529.144286,721.262623 535.408673,708.789171">
        <param key="building" value="yes"/>
        <param key="height" value="13.0"/>
    </poly>
    <poly id="2265" type="building" color="255,230,230" fill="1" layer="-1.00" shape="528.655425,672.847364 546.151897,681.579332 538.570222,696.689941 521.074161,687.946881 528.655425,672.847364">
        <param key="building" value="yes"/>
        <param key="building:levels" value="10"/>
    </poly>
    <poly id="2270" type="building" color="255,230,230" fill="1" height="24.20" layer="-1.00" shape="547.529416,681.803616 567.435269,691.740320 559.909719,706.730400 540.003909,696.793722 547.529416,681.803616">
        <param key="building" value="yes"/>
        <param key="height" value="24.2"/>
    </poly>
    <poly id="2275" type="building" color="255,230,230" fill="1" height="22.60" layer="-1.00" shape="534.515690,782.826109 548.503226,762.111663 561.632874,770.930679 547.645308,791.645093 534.515690,782.826109">
        <param key="building" value="yes"/>
        <param key="height" value="22.6"/>
    </poly>
    <poly id="2280" type="building" color="255,230,230" fill="1" layer="-1.00" shape="550.540191,758.664209 565.993415,735.773794 575.554995,742.192122 560.101746,765.082512 550.540191,758.664209">
        <param key="building" value="yes"/>
        <param key="building:levels" value="12"/>
    </poly>
    <poly id="2285" type="building" color="255,230,230" fill="1" height="18.70" layer="-1.00" shape="499.872306,770.492037 515.168694,747.829882 526.878241,755.699904 511.582196,778.350915 499.872306,770.492037">
        <param key="building" value="yes"/>
        <param key="height" value="18.7"/>
    </poly>
    <poly id="2290" type="building" color="255,230,230" fill="1" height="35.40" layer="-1.00" shape="515.690149,744.275893 528.408531,725.432480 541.749522,734.392055 529.031484,753.224325 515.690149,744.275893">
        <param key="building" value="yes"/>
        <param key="height" value="35.4"/>
    </poly>
    <poly id="2295" type="building" color="255,230,230" fill="1" height="17.90" layer="-1.00" shape="528.333683,806.595390 544.564333,804.893021 546.101448,819.430929 529.863774,821.121928 528.333683,806.595390">
        <param key="building" value="yes"/>
        <param key="height" value="17.9"/>
    </poly>
    <poly id="2300" type="building" color="255,230,230" fill="1" height="20.10" layer="-1.00" shape="548.344573,805.854453 571.539523,803.429229 573.125967,818.491735 549.938514,820.917201 548.344573,805.854453">
        <param key="building" value="yes"/>
        <param key="height" value="20.1"/>
    </poly>
    <poly id="2305" type="building" color="255,230,230" fill="1" height="14.40" layer="-1.00" shape="574.194015,801.549065 590.274821,799.875169 591.353470,810.102987 575.272318,811.787993 574.194015,801.549065">
        <param key="building" value="yes"/>
        <param key="height" value="14.4"/>
    </poly>
    <poly id="2310" type="building" color="255,230,230" fill="1" height="34.80" layer="-1.00" shape="593.756538,799.969886 620.493572,797.174305 622.087329,812.237078 595.350363,815.032650 593.756538,799.969886">
        <param key="building" value="yes"/>
        <param key="height" value="34.8"/>
    </poly>
    <poly id="2315" type="building" color="255,230,230" fill="1" height="38.10" layer="-1.00" shape="623.568878,796.732454 636.690836,795.359810 638.086217,808.568977 624.956850,809.941367 623.568878,796.732454">
        <param key="building" value="yes"/>
        <param key="height" value="38.1"/>
    </poly>
    <poly id="2320" type="building" color="255,230,230" fill="1" height="18.30" layer="-1.00" shape="580.909862,772.312549 604.082654,769.886703 605.826513,786.467671 582.661224,788.893758 580.909862,772.312549">
        <param key="building" value="yes"/>
        <param key="height" value="18.3"/>
    </poly>
    <poly id="2325" type="building" color="255,230,230" fill="1" height="16.90" layer="-1.00" shape="500.299651,808.769282 509.471948,832.764908 498.165386,837.069347 488.985986,813.062377 500.299651,808.769282">
        <param key="building" value="yes"/>
        <param key="height" value="16.9"/>
    </poly>
    <poly id="2330" type="building" color="255,230,230" fill="1" height="30.70" layer="-1.00" shape="510.933171,835.595521 519.639530,858.385022 503.370210,864.570000 494.656361,841.780275 510.933171,835.595521">
        <param key="building" value="yes"/>
        <param key="height" value="30.7"/>
    </poly>
    <poly id="2335" type="building" color="255,230,230" fill="1" layer="-1.00" shape="542.880669,823.539571 548.767385,838.935648 535.002075,844.169913 529.123140,828.762988 542.880669,823.539571">
        <param key="building" value="yes"/>
        <param key="building:levels" value="8"/>
    </poly>
    <poly id="2340" type="building" color="255,230,230" fill="1" layer="-1.00" shape="523.959782,871.202823 535.619217,888.094526 526.739871,894.182732 515.087863,877.291297 523.959782,871.202823">
        <param key="building" value="yes"/>
        <param key="building:levels" value="3"/>
    </poly>
    <poly id="2345" type="building" color="255,230,230" fill="1" layer="-1.00" shape="551.987268,850.815294 562.432285,865.952830 550.351696,874.236589 539.906666,859.099075 551.987268,850.815294">
        <param key="building" value="yes"/>
        <param key="building:levels" value="8"/>
    </poly>
    <poly id="2350" type="building" color="255,230,230" fill="1" height="31.90" layer="-1.00" shape="564.099434,866.420500 578.612514,887.469212 565.990789,896.124174 551.477689,875.075495 564.099434,866.420500">
        <param key="building" value="yes"/>
        <param key="height" value="31.9"/>
    </poly>
    <poly id="2355" type="building" color="255,230,230" fill="1" layer="-1.00" shape="464.635830,937.725720 473.341758,957.644587 462.483173,962.364665 453.777216,942.445815 464.635830,937.725720">
        <param key="building" value="yes"/>
        <param key="building:levels" value="5"/>
    </poly>
    <poly id="2360" type="building" color="255,230,230" fill="1" height="33.40" layer="-1.00" shape="482.278731,979.329165 497.678434,999.695371 488.343623,1006.714054 472.936472,986.347623 482.278731,979.329165">
        <param key="building" value="yes"/>
        <param key="height" value="33.4"/>
    </poly>
    <poly id="2365" type="building" color="255,230,230" fill="1" layer="-1.00" shape="504.706561,997.950928 517.604120,1014.995452 504.724917,1024.676616 491.827347,1007.632121 504.706561,997.950928">
        <param key="building" value="yes"/>
        <param key="building:levels" value="10"/>
    </poly>
    <poly id="2370" type="building" color="255,230,230" fill="1" layer="-1.00" shape="477.269023,927.390882 496.730650,925.919273 497.835313,940.476022 478.374108,941.936513 477.269023,927.390882">
        <param key="building" value="yes"/>
        <param key="building:levels" value="9"/>
    </poly>
    <poly id="2375" type="building" color="255,230,230" fill="1" height="15.20" layer="-1.00" shape="499.002780,926.996928 523.771733,925.136200 524.813950,938.889777 500.044682,940.761612 499.002780,926.996928">
        <param key="building" value="yes"/>
        <param key="height" value="15.2"/>
    </poly>
    <poly id="2380" type="building" color="255,230,230" fill="1" height="32.60" layer="-1.00" shape="527.751332,925.258729 550.169187,923.563929 551.522472,941.355639 529.104686,943.050433 527.751332,925.258729">
        <param key="building" value="yes"/>
        <param key="height" value="32.6"/>
    </poly>
    <poly id="2385" type="building" color="255,230,230" fill="1" layer="-1.00" shape="454.872838,901.605062 479.671998,899.734027 480.689083,913.130706 455.889979,915.001736 454.872838,901.605062">
        <param key="building" value="yes"/>
        <param key="building:levels" value="9"/>
    </poly>
    <poly id="2390" type="building" color="255,230,230" fill="1" height="39.90" layer="-1.00" shape="481.603555,896.983962 493.913336,896.062161 495.120500,912.001995 482.817817,912.935155 481.603555,896.983962">
        <param key="building" value="yes"/>
        <param key="height" value="39.9"/>
    </poly>
    <poly id="2395" type="building" color="255,230,230" fill="1" layer="-1.00" shape="496.380044,899.772124 516.774862,898.231778 517.802630,911.751216 497.408233,913.280444 496.380044,899.772124">
        <param key="building" value="yes"/>
        <param key="building:levels" value="12"/>
    </poly>
    <poly id="2400" type="building" color="255,230,230" fill="1" height="39.20" layer="-1.00" shape="540.579067,1048.578206 560.876517,1048.369919 561.036702,1063.328889 540.746369,1063.548537 540.579067,1048.578206">
        <param key="building" value="yes"/>
        <param key="height" value="39.2"/>
    </poly>
    <poly id="2405" type="building" color="255,230,230" fill="1" layer="-1.00" shape="528.781856,1024.271805 549.102075,1024.053110 549.212356,1034.070377 528.892172,1034.289070 528.781856,1024.271805">
        <param key="building" value="yes"/>
        <param key="building:levels" value="9"/>
    </poly>
    <poly id="2410" type="building" color="255,230,230" fill="1" layer="-1.00" shape="576.883855,1048.640641 597.430261,1044.568934 599.896012,1056.946217 579.349647,1061.017914 576.883855,1048.640641">
        <param key="building" value="yes"/>
        <param key="building:levels" value="8"/>
    </poly>
    <poly id="2415" type="building" color="255,230,230" fill="1" height="22.20" layer="-1.00" shape="598.645647,1044.075713 614.904139,1040.861356 617.828809,1055.534938 601.569982,1058.760400 598.645647,1044.075713">
        <param key="building" value="yes"/>
        <param key="height" value="22.2"/>
    </poly>
    <poly id="2420" type="building" color="255,230,230" fill="1" height="10.20" layer="-1.00" shape="572.681574,1017.691065 599.989535,1012.277723 603.214917,1028.418928 575.907028,1033.832253 572.681574,1017.691065">
        <param key="building" value="yes"/>
        <param key="height" value="10.2"/>
    </poly>
    <poly id="2425" type="building" color="255,230,230" fill="1" layer="-1.00" shape="603.848682,1017.091512 619.582880,1013.970809 621.914446,1025.687149 606.188088,1028.796981 603.848682,1017.091512">
        <param key="building" value="yes"/>
        <param key="building:levels" value="6"/>
    </poly>
    <poly id="2430" type="building" color="255,230,230" fill="1" height="35.00" layer="-1.00" shape="654.707886,55.918573 671.390624,60.773815 666.956097,75.945550 650.273401,71.090321 654.707886,55.918573">
        <param key="building" value="yes"/>
        <param key="height" value="35.0"/>
    </poly>
    <poly id="2435" type="building" color="255,230,230" fill="1" layer="-1.00" shape="674.113304,60.642778 697.751168,67.511996 694.410989,78.926466 670.773170,72.057260 674.113304,60.642778">
        <param key="building" value="yes"/>
        <param key="building:levels" value="8"/>
    </poly>
    <poly id="2440" type="building" color="255,230,230" fill="1" layer="-1.00" shape="646.449106,24.432190 662.667397,29.149408 658.645555,42.899739 642.427302,38.182531 646.449106,24.432190">
        <param key="building" value="yes"/>
        <param key="building:levels" value="3"/>
    </poly>
    <poly id="2445" type="building" color="255,230,230" fill="1" height="36.80" layer="-1.00" shape="665.259345,30.471502 684.759563,36.144648 681.141796,48.506647 661.648683,42.844876 665.259345,30.471502">
        <param key="building" value="yes"/>
        <param key="height" value="36.8"/>
    </poly>
    <poly id="2450" type="building" color="255,230,230" fill="1" height="24.20" layer="-1.00" shape="687.845443,32.076029 704.816109,37.007798 699.868320,53.931327 682.898075,48.988458 687.845443,32.076029">
        <param key="building" value="yes"/>
        <param key="height" value="24.2"/>
    </poly>
    <poly id="2455" type="building" color="255,230,230" fill="1" layer="-1.00" shape="658.565095,181.607036 646.798028,198.468364 635.568699,190.681055 647.335746,173.819704 658.565095,181.607036">
        <param key="building" value="yes"/>
        <param key="building:levels" value="4"/>
    </poly>
    <poly id="2460" type="building" color="255,230,230" fill="1" layer="-1.00" shape="644.265543,200.920044 635.791933,213.074413 627.342617,207.216338 635.823654,195.062206 644.265543,200.920044">
        <param key="building" value="yes"/>
        <param key="building:levels" value="5"/>
    </poly>
    <poly id="2465" type="building" color="255,230,230" fill="1" height="11.50" layer="-1.00" shape="683.036899,197.994875 667.216729,220.672465 654.459319,211.821285 670.279458,189.143661 683.036899,197.994875">
        <param key="building" value="yes"/>
        <param key="height" value="11.5"/>
    </poly>
    <poly id="2470" type="building" color="255,230,230" fill="1" layer="-1.00" shape="663.680436,219.975077 650.293699,239.162973 638.911981,231.259269 652.298321,212.082461 663.680436,219.975077">
        <param key="building" value="yes"/>
        <param key="building:levels" value="5"/>
    </poly>
    <poly id="2475" type="building" color="255,230,230" fill="1" height="30.10" layer="-1.00" shape="699.769992,135.082362 705.381533,121.674762 717.000393,126.515732 711.381389,139.923071 699.769992,135.082362">
        <param key="building" value="yes"/>
        <param key="height" value="30.1"/>
    </poly>
    <poly id="2480" type="building" color="255,230,230" fill="1" height="31.90" layer="-1.00" shape="705.304344,120.426035 711.255983,106.206533 721.398709,110.430464 715.447047,124.649957 705.304344,120.426035">
        <param key="building" value="yes"/>
        <param key="height" value="31.9"/>
    </poly>
    <poly id="2485" type="building" color="255,230,230" fill="1" layer="-1.00" shape="711.415317,102.573627 716.524238,90.384149 726.879729,94.704249 721.770788,106.893719 711.415317,102.573627">
        <param key="building" value="yes"/>
        <param key="building:levels" value="7"/>
    </poly>
    <poly id="2490" type="building" color="255,230,230" fill="1" height="12.30" layer="-1.00" shape="677.675566,123.069057 685.699544,103.912390 695.607607,108.028253 687.583600,127.184907 677.675566,123.069057">
        <param key="building" value="yes"/>
        <param key="height" value="12.3"/>
    </poly>
    <poly id="2495" type="building" color="255,230,230" fill="1" height="32.70" layer="-1.00" shape="681.742515,100.441565 688.511543,84.280176 702.546891,90.125790 695.777828,106.287164 681.742515,100.441565">
        <param key="building" value="yes"/>
        <param key="height" value="32.7"/>
    </poly>
    <poly id="2500" type="building" color="255,230,230" fill="1" layer="-1.00" shape="696.461619,166.602903 713.252520,164.241032 715.110715,177.421254 698.319852,179.783117 696.461619,166.602903">
        <param key="building" value="yes"/>
        <param key="building:levels" value="6"/>
    </poly>
    <poly id="2505" type="building" color="255,230,230" fill="1" height="8.80" layer="-1.00" shape="716.083564,162.878654 729.753827,160.968256 731.541026,173.600915 717.870792,175.511309 716.083564,162.878654">
        <param key="building" value="yes"/>
        <param key="height" value="8.8"/>
    </poly>
    <poly id="2510" type="building" color="255,230,230" fill="1" height="21.80" layer="-1.00" shape="733.220522,162.186274 758.765675,158.605639 760.889803,173.619516 735.337275,177.199889 733.220522,162.186274">
        <param key="building" value="yes"/>
        <param key="height" value="21.8"/>
    </poly>
    <poly id="2515" type="building" color="255,230,230" fill="1" height="39.50" layer="-1.00" shape="761.210496,158.320665 774.260006,156.489638 776.611843,173.146729 763.562742,174.966636 761.210496,158.320665">
        <param key="building" value="yes"/>
        <param key="height" value="39.5"/>
    </poly>
    <poly id="2520" type="building" color="255,230,230" fill="1" layer="-1.00" shape="715.634429,133.034269 730.285227,130.978804 732.769856,148.563804 718.119101,150.619261 715.634429,133.034269">
        <param key="building" value="yes"/>
        <param key="building:levels" value="3"/>
    </poly>
    <poly id="2525" type="building" color="255,230,230" fill="1" layer="-1.00" shape="731.952211,131.457630 748.510761,129.143677 750.586632,143.822140 734.020683,146.135835 731.952211,131.457630">
        <param key="building" value="yes"/>
        <param key="building:levels" value="7"/>
    </poly>
    <poly id="2530" type="building" color="255,230,230" fill="1" height="39.80" layer="-1.00" shape="686.140684,211.784377 692.881047,237.690118 682.100811,240.476544 675.352965,214.570568 686.140684,211.784377">
        <param key="building" value="yes"/>
        <param key="height" value="39.8"/>
    </poly>
    <poly id="2535" type="building" color="255,230,230" fill="1" height="23.30" layer="-1.00" shape="704.852492,185.944046 709.897703,205.339652 699.199970,208.106571 694.154728,188.710976 704.852492,185.944046">
        <param key="building" value="yes"/>
        <param key="height" value="23.3"/>
    </poly>
    <poly id="2540" type="building" color="255,230,230" fill="1" layer="-1.00" shape="712.624298,205.976475 717.023764,222.869248 703.584032,226.345081 699.192343,209.441456 712.624298,205.976475">
        <param key="building" value="yes"/>
        <param key="building:levels" value="3"/>
    </poly>
    <poly id="2545" type="building" color="255,230,230" fill="1" height="20.20" layer="-1.00" shape="715.102256,225.975626 718.189114,237.828628 707.461307,240.605643 704.374430,228.752648 715.102256,225.975626">
        <param key="building" value="yes"/>
        <param key="height" value="20.2"/>
    </poly>
    <poly id="2550" type="building" color="255,230,230" fill="1" height="35.90" layer="-1.00" shape="608.901147,257.610310 617.058682,281.905753 604.511340,286.090482 596.353760,261.795058 608.901147,257.610310">
        <param key="building" value="yes"/>
        <param key="height" value="35.9"/>
    </poly>
    <poly id="2555" type="building" color="255,230,230" fill="1" height="34.60" layer="-1.00" shape="618.502355,283.267141 624.906447,302.341150 608.013301,307.982039 601.609161,288.908049 618.502355,283.267141">
        <param key="building" value="yes"/>
        <param key="height" value="34.6"/>
    </poly>
    <poly id="2560" type="building" color="255,230,230" fill="1" layer="-1.00" shape="627.042046,305.494848 633.473593,324.636550 618.071634,329.782324 611.640418,310.629527 627.042046,305.494848">
        <param key="building" value="yes"/>
        <param key="building:levels" value="9"/>
    </poly>
    <poly id="2565" type="building" color="255,230,230" fill="1" layer="-1.00" shape="645.659952,260.046879 652.327957,279.908621 639.291094,284.254847 632.622678,264.404234 645.659952,260.046879">
        <param key="building" value="yes"/>
        <param key="building:levels" value="8"/>
    </poly>
    <poly id="2570" type="building" color="255,230,230" fill="1" layer="-1.00" shape="654.632758,280.464489 662.424974,303.657371 649.553671,307.953504 641.761785,284.749527 654.632758,280.464489">
        <param key="building" value="yes"/>
        <param key="building:levels" value="11"/>
    </poly>
    <poly id="2575" type="building" color="255,230,230" fill="1" height="27.20" layer="-1.00" shape="667.538215,260.748630 689.222263,261.911239 688.580480,273.917071 666.896105,272.765578 667.538215,260.748630">
        <param key="building" value="yes"/>
        <param key="height" value="27.2"/>
    </poly>
    <poly id="2580" type="building" color="255,230,230" fill="1" height="23.40" layer="-1.00" shape="673.145227,335.671588 685.378803,319.549201 698.364889,329.342754 686.131294,345.465113 673.145227,335.671588">
        <param key="building" value="yes"/>
        <param key="height" value="23.4"/>
    </poly>
    <poly id="2585" type="building" color="255,230,230" fill="1" layer="-1.00" shape="663.272270,297.944735 667.250156,286.607314 683.200503,292.183476 679.230400,303.510024 663.272270,297.944735">
        <param key="building" value="yes"/>
        <param key="building:levels" value="4"/>
    </poly>
    <poly id="2590" type="building" color="255,230,230" fill="1" height="20.20" layer="-1.00" shape="671.110301,360.548100 684.110263,361.062856 683.539162,375.618961 670.539233,375.104205 671.110301,360.548100">
        <param key="building" value="yes"/>
        <param key="height" value="20.2"/>
    </poly>
    <poly id="2595" type="building" color="255,230,230" fill="1" height="15.60" layer="-1.00" shape="686.369371,360.983011 711.692761,361.978757 711.251519,373.112363 685.928179,372.116618 686.369371,360.983011">
        <param key="building" value="yes"/>
        <param key="height" value="15.6"/>
    </poly>
    <poly id="2600" type="building" color="255,230,230" fill="1" layer="-1.00" shape="648.800664,482.842847 649.381881,502.555716 631.857330,503.068370 631.276053,483.355505 648.800664,482.842847">
        <param key="building" value="yes"/>
        <param key="building:levels" value="9"/>
    </poly>
    <poly id="2605" type="building" color="255,230,230" fill="1" height="38.30" layer="-1.00" shape="643.818159,506.574461 644.384940,525.830671 632.227634,526.178759 631.660438,506.933665 643.818159,506.574461">
        <param key="building" value="yes"/>
        <param key="height" value="38.3"/>
    </poly>
    <poly id="2610" type="building" color="255,230,230" fill="1" height="9.00" layer="-1.00" shape="657.188615,469.239231 668.914806,472.859875 663.845470,489.200774 652.119311,485.580140 657.188615,469.239231">
        <param key="building" value="yes"/>
        <param key="height" value="9.0"/>
    </poly>
    <poly id="2615" type="building" color="255,230,230" fill="1" height="29.00" layer="-1.00" shape="646.784444,551.045342 661.885867,534.218212 673.526162,544.600706 658.424727,561.427806 646.784444,551.045342">
        <param key="building" value="yes"/>
        <param key="height" value="29.0"/>
    </poly>
    <poly id="2620" type="building" color="255,230,230" fill="1" layer="-1.00" shape="670.570542,520.869364 680.185444,499.563190 689.406977,503.700519 679.792045,525.006678 670.570542,520.869364">
        <param key="building" value="yes"/>
        <param key="building:levels" value="5"/>
    </poly>
    <poly id="2625" type="building" color="255,230,230" fill="1" layer="-1.00" shape="681.009957,497.187644 687.494587,482.830280 703.935026,490.203198 697.449988,504.571658 681.009957,497.187644">
        <param key="building" value="yes"/>
        <param key="building:levels" value="7"/>
    </poly>
    <poly id="2630" type="building" color="255,230,230" fill="1" layer="-1.00" shape="625.047676,574.091621 646.643058,581.181416 641.054579,598.127951 619.451818,591.037925 625.047676,574.091621">
        <param key="building" value="yes"/>
        <param key="building:levels" value="8"/>
    </poly>
    <poly id="2635" type="building" color="255,230,230" fill="1" height="16.60" layer="-1.00" shape="650.413042,582.009048 671.205442,588.838307 665.932040,604.827432 645.132256,597.997941 650.413042,582.009048">
        <param key="building" value="yes"/>
        <param key="height" value="16.6"/>
    </poly>
    <poly id="2640" type="building" color="255,230,230" fill="1" layer="-1.00" shape="675.079927,589.658341 692.027616,595.223597 686.928664,610.673387 669.981018,605.108145 675.079927,589.658341">
        <param key="building" value="yes"/>
        <param key="building:levels" value="11"/>
    </poly>
    <poly id="2645" type="building" color="255,230,230" fill="1" height="38.10" layer="-1.00" shape="695.320515,595.401032 720.767833,603.755458 716.812587,615.750048 691.357881,607.395388 695.320515,595.401032">
        <param key="building" value="yes"/>
        <param key="height" value="38.1"/>
    </poly>
    <poly id="2650" type="building" color="255,230,230" fill="1" layer="-1.00" shape="679.207435,555.917824 704.006735,564.061239 700.076808,575.967682 675.284996,567.824532 679.207435,555.917824">
        <param key="building" value="yes"/>
        <param key="building:levels" value="13"/>
    </poly>
    <poly id="2655" type="building" color="255,230,230" fill="1" layer="-1.00" shape="707.454504,565.834931 732.217282,573.954993 728.320043,585.773508 703.557686,577.642348 707.454504,565.834931">
        <param key="building" value="yes"/>
        <param key="building:levels" value="9"/>
    </poly>
    <poly id="2660" type="building" color="255,230,230" fill="1" layer="-1.00" shape="581.517367,695.929497 602.909350,707.952344 595.071469,721.819272 573.679525,709.796453 581.517367,695.929497">
        <param key="building" value="yes"/>
        <param key="building:levels" value="13"/>
    </poly>
    <poly id="2665" type="building" color="255,230,230" fill="1" height="12.80" layer="-1.00" shape="603.554548,714.015536 622.578308,724.712768 617.353652,733.938845 598.329542,723.252744 603.554548,714.015536">
        <param key="building" value="yes"/>
        <param key="height" value="12.8"/>
    </poly>
    <poly id="2670" type="building" color="255,230,230" fill="1" layer="-1.00" shape="635.750574,729.160796 645.404212,741.701740 632.388050,751.667340 622.734404,739.126418 635.750574,729.160796">
        <param key="building" value="yes"/>
        <param key="building:levels" value="10"/>
    </poly>
    <poly id="2675" type="building" color="255,230,230" fill="1" height="9.90" layer="-1.00" shape="647.297645,743.857090 664.357043,766.026317 651.333832,775.980510 634.274420,753.811322 647.297645,743.857090">
        <param key="building" value="yes"/>
        <param key="height" value="9.9"/>
    </poly>
    <poly id="2680" type="building" color="255,230,230" fill="1" layer="-1.00" shape="673.570085,774.391314 685.393611,764.241079 696.331239,776.903160 684.515154,787.053622 673.570085,774.391314">
        <param key="building" value="yes"/>
        <param key="building:levels" value="5"/>
    </poly>
    <poly id="2685" type="building" color="255,230,230" fill="1" height="31.80" layer="-1.00" shape="687.877360,763.011672 701.733281,751.105085 708.678480,759.149132 694.822562,771.055702 687.877360,763.011672">
        <param key="building" value="yes"/>
        <param key="height" value="31.8"/>
    </poly>
    <poly id="2690" type="building" color="255,230,230" fill="1" height="12.20" layer="-1.00" shape="702.330325,750.179427 715.043665,739.258072 722.684200,748.104345 709.978301,759.025934 702.330325,750.179427">
        <param key="building" value="yes"/>
        <param key="height" value="12.2"/>
    </poly>
    <poly id="2695" type="building" color="255,230,230" fill="1" height="12.10" layer="-1.00" shape="663.568673,742.289917 678.007060,729.891043 688.751794,742.312970 674.305598,754.722680 663.568673,742.289917">
        <param key="building" value="yes"/>
        <param key="height" value="12.1"/>
    </poly>
    <poly id="2700" type="building" color="255,230,230" fill="1" height="36.90" layer="-1.00" shape="680.911007,731.668699 694.904976,719.644344 703.721331,729.843001 689.719926,741.867085 680.911007,731.668699">
        <param key="building" value="yes"/>
        <param key="height" value="36.9"/>
    </poly>
    <poly id="2705" type="building" color="255,230,230" fill="1" height="26.60" layer="-1.00" shape="571.207544,934.562350 578.140342,945.854673 564.722581,954.048968 557.789769,942.756661 571.207544,934.562350">
        <param key="building" value="yes"/>
        <param key="height" value="26.6"/>
    </poly>
    <poly id="2710" type="building" color="255,230,230" fill="1" layer="-1.00" shape="580.057963,947.510139 587.992748,960.449435 577.038225,967.135412 569.095615,954.206996 580.057963,947.510139">
        <param key="building" value="yes"/>
        <param key="building:levels" value="5"/>
    </poly>
    <poly id="2715" type="building" color="255,230,230" fill="1" height="15.90" layer="-1.00" shape="587.577399,962.838736 596.557667,977.459846 583.147758,985.643233 574.174910,971.022394 587.577399,962.838736">
        <param key="building" value="yes"/>
        <param key="height" value="15.9"/>
    </poly>
    <poly id="2720" type="building" color="255,230,230" fill="1" layer="-1.00" shape="598.254602,980.142640 606.655539,993.831958 594.765677,1001.098412 586.364725,987.409112 598.254602,980.142640">
        <param key="building" value="yes"/>
        <param key="building:levels" value="11"/>
    </poly>
    <poly id="2725" type="building" color="255,230,230" fill="1" height="24.70" layer="-1.00" shape="611.169293,952.349434 621.200984,968.697094 612.496551,974.012209 602.464847,957.664565 611.169293,952.349434">
        <param key="building" value="yes"/>
        <param key="height" value="24.7"/>
    </poly>
    <poly id="2730" type="building" color="255,230,230" fill="1" height="25.70" layer="-1.00" shape="625.354921,969.170463 633.318578,982.133052 621.999182,989.040333 614.035513,976.077760 625.354921,969.170463">
        <param key="building" value="yes"/>
        <param key="height" value="25.7"/>
    </poly>
    <poly id="2735" type="building" color="255,230,230" fill="1" layer="-1.00" shape="597.516555,899.274992 623.090379,906.042268 619.349042,920.102440 593.775652,913.324065 597.516555,899.274992">
        <param key="building" value="yes"/>
        <param key="building:levels" value="3"/>
    </poly>
    <poly id="2740" type="building" color="255,230,230" fill="1" layer="-1.00" shape="628.374835,938.908576 647.932777,945.429321 644.423971,955.892409 624.866062,949.371675 628.374835,938.908576">
        <param key="building" value="yes"/>
        <param key="building:levels" value="12"/>
    </poly>
    <poly id="2745" type="building" color="255,230,230" fill="1" height="29.00" layer="-1.00" shape="650.768311,946.359079 672.240603,953.522808 667.588429,967.429953 646.108374,960.277103 650.768311,946.359079">
        <param key="building" value="yes"/>
        <param key="height" value="29.0"/>
    </poly>
    <poly id="2750" type="building" color="255,230,230" fill="1" height="8.10" layer="-1.00" shape="637.874793,910.143957 653.294231,915.290636 648.592598,929.340773 633.173196,924.194105 637.874793,910.143957">
        <param key="building" value="yes"/>
        <param key="height" value="8.1"/>
    </poly>
    <poly id="2755" type="building" color="255,230,230" fill="1" layer="-1.00" shape="657.247823,915.301119 678.366949,922.341734 672.729908,939.186466 651.603403,932.145621 657.247823,915.301119">
        <param key="building" value="yes"/>
        <param key="building:levels" value="5"/>
    </poly>
    <poly id="2760" type="building" color="255,230,230" fill="1" layer="-1.00" shape="659.944500,1011.199385 670.061276,996.430043 679.859141,1003.112425 669.735284,1017.870387 659.944500,1011.199385">
        <param key="building" value="yes"/>
        <param key="building:levels" value="5"/>
    </poly>
    <poly id="2765" type="building" color="255,230,230" fill="1" height="33.10" layer="-1.00" shape="669.137122,994.017976 676.207511,983.707990 684.680865,989.478018 677.610092,999.799106 669.137122,994.017976">
        <param key="building" value="yes"/>
        <param key="height" value="33.1"/>
    </poly>
    <poly id="2770" type="building" color="255,230,230" fill="1" layer="-1.00" shape="639.998618,993.850890 652.041042,976.286800 661.423975,982.688174 649.381534,1000.252245 639.998618,993.850890">
        <param key="building" value="yes"/>
        <param key="building:levels" value="9"/>
    </poly>
    <poly id="2775" type="building" color="255,230,230" fill="1" height="17.50" layer="-1.00" shape="670.837825,1038.457526 689.229977,1039.554173 688.383642,1053.655993 669.991910,1052.548234 670.837825,1038.457526">
        <param key="building" value="yes"/>
        <param key="height" value="17.5"/>
    </poly>
    <poly id="2780" type="building" color="255,230,230" fill="1" layer="-1.00" shape="692.801346,1038.528227 716.461943,1039.946707 715.794127,1051.172843 692.126139,1049.754115 692.801346,1038.528227">
        <param key="building" value="yes"/>
        <param key="building:levels" value="12"/>
    </poly>
    <poly id="2785" type="building" color="255,230,230" fill="1" height="21.30" layer="-1.00" shape="720.142148,1042.106530 737.189193,1043.124731 736.533667,1053.984116 719.486655,1052.965916 720.142148,1042.106530">
        <param key="building" value="yes"/>
        <param key="height" value="21.3"/>
    </poly>
    <poly id="2790" type="building" color="255,230,230" fill="1" layer="-1.00" shape="688.664609,1008.526460 711.857129,1009.918052 710.832158,1026.895552 687.647145,1025.504212 688.664609,1008.526460">
        <param key="building" value="yes"/>
        <param key="building:levels" value="3"/>
    </poly>
    <poly id="2795" type="building" color="255,230,230" fill="1" height="22.70" layer="-1.00" shape="756.698857,78.527764 773.305996,100.248068 761.070547,109.538763 744.463394,87.818494 756.698857,78.527764">
        <param key="building" value="yes"/>
        <param key="height" value="22.7"/>
    </poly>
    <poly id="2800" type="building" color="255,230,230" fill="1" height="19.10" layer="-1.00" shape="742.343216,68.031631 757.913214,63.893150 761.010191,75.446104 745.439847,79.595690 742.343216,68.031631">
        <param key="building" value="yes"/>
        <param key="height" value="19.1"/>
    </poly>
    <poly id="2805" type="building" color="255,230,230" fill="1" height="12.50" layer="-1.00" shape="744.860946,37.441379 763.429813,32.491365 767.479950,47.592239 748.911125,52.542238 744.860946,37.441379">
        <param key="building" value="yes"/>
        <param key="height" value="12.5"/>
    </poly>
    <poly id="2810" type="building" color="255,230,230" fill="1" height="14.40" layer="-1.00" shape="793.283336,116.307253 795.160214,104.120426 806.118225,105.801774 804.241324,117.988598 793.283336,116.307253">
        <param key="building" value="yes"/>
        <param key="height" value="14.4"/>
    </poly>
    <poly id="2815" type="building" color="255,230,230" fill="1" layer="-1.00" shape="796.055878,101.624897 798.562367,85.331424 808.646360,86.872125 806.139468,103.176707 796.055878,101.624897">
        <param key="building" value="yes"/>
        <param key="building:levels" value="8"/>
    </poly>
    <poly id="2820" type="building" color="255,230,230" fill="1" height="10.60" layer="-1.00" shape="772.425514,88.558223 776.189248,64.107014 787.732773,65.874763 783.976430,90.326217 772.425514,88.558223">
        <param key="building" value="yes"/>
        <param key="height" value="10.6"/>
    </poly>
    <poly id="2825" type="building" color="255,230,230" fill="1" layer="-1.00" shape="805.322329,150.068377 827.999202,146.302588 830.213461,159.517089 807.536638,163.282867 805.322329,150.068377">
        <param key="building" value="yes"/>
        <param key="building:levels" value="4"/>
    </poly>
    <poly id="2830" type="building" color="255,230,230" fill="1" layer="-1.00" shape="829.610293,147.335874 847.344301,144.394166 849.508726,157.317719 831.767317,160.259169 829.610293,147.335874">
        <param key="building" value="yes"/>
        <param key="building:levels" value="6"/>
    </poly>
    <poly id="2835" type="building" color="255,230,230" fill="1" height="22.50" layer="-1.00" shape="802.506527,120.633929 827.213273,116.524717 829.929187,132.760158 805.222880,136.858244 802.506527,120.633929">
        <param key="building" value="yes"/>
        <param key="height" value="22.5"/>
    </poly>
    <poly id="2840" type="building" color="255,230,230" fill="1" layer="-1.00" shape="713.391676,306.115658 717.434437,319.881118 707.439466,322.794019 703.396684,309.028567 713.391676,306.115658">
        <param key="building" value="yes"/>
        <param key="building:levels" value="5"/>
    </poly>
    <poly id="2845" type="building" color="255,230,230" fill="1" height="16.20" layer="-1.00" shape="716.711756,322.549364 720.773821,336.404486 705.251012,340.934027 701.181476,327.078666 716.711756,322.549364">
        <param key="building" value="yes"/>
        <param key="height" value="16.2"/>
    </poly>
    <poly id="2850" type="building" color="255,230,230" fill="1" height="10.60" layer="-1.00" shape="732.188016,278.642715 736.577593,293.610349 723.777325,297.341272 719.387718,282.373648 732.188016,278.642715">
        <param key="building" value="yes"/>
        <param key="height" value="10.6"/>
    </poly>
    <poly id="2855" type="building" color="255,230,230" fill="1" layer="-1.00" shape="736.006904,297.073661 741.291981,315.086601 729.364346,318.557562 724.079236,300.544635 736.006904,297.073661">
        <param key="building" value="yes"/>
        <param key="building:levels" value="12"/>
    </poly>
    <poly id="2860" type="building" color="255,230,230" fill="1" layer="-1.00" shape="714.725225,386.524913 708.326178,402.097885 697.042592,397.490688 703.441612,381.917704 714.725225,386.524913">
        <param key="building" value="yes"/>
        <param key="building:levels" value="8"/>
    </poly>
    <poly id="2865" type="building" color="255,230,230" fill="1" layer="-1.00" shape="705.717655,403.489992 697.201276,424.232242 686.086572,419.697497 694.610354,398.955482 705.717655,403.489992">
        <param key="building" value="yes"/>
        <param key="building:levels" value="4"/>
    </poly>
    <poly id="2870" type="building" color="255,230,230" fill="1" height="21.00" layer="-1.00" shape="695.812855,426.989376 687.475125,447.292594 672.922596,441.351697 681.267718,421.048709 695.812855,426.989376">
        <param key="building" value="yes"/>
        <param key="height" value="21.0"/>
    </poly>
    <poly id="2875" type="building" color="255,230,230" fill="1" layer="-1.00" shape="743.033010,386.463994 736.235774,403.024911 723.005663,397.617898 729.802492,381.068080 743.033010,386.463994">
        <param key="building" value="yes"/>
        <param key="building:levels" value="6"/>
    </poly>
    <poly id="2880" type="building" color="255,230,230" fill="1" layer="-1.00" shape="736.871820,405.149142 729.377751,423.388946 716.132807,417.981449 723.627212,399.730514 736.871820,405.149142">
        <param key="building" value="yes"/>
        <param key="building:levels" value="12"/>
    </poly>
    <poly id="2885" type="building" color="255,230,230" fill="1" layer="-1.00" shape="727.570245,425.542298 722.103573,438.854603 708.491221,433.301257 713.958238,419.977826 727.570245,425.542298">
        <param key="building" value="yes"/>
        <param key="building:levels" value="10"/>
    </poly>
    <poly id="2890" type="building" color="255,230,230" fill="1" height="31.40" layer="-1.00" shape="718.332491,439.829335 708.259428,464.346651 697.534192,459.969610 707.599776,435.452026 718.332491,439.829335">
        <param key="building" value="yes"/>
        <param key="height" value="31.4"/>
    </poly>
    <poly id="2895" type="building" color="255,230,230" fill="1" height="36.50" layer="-1.00" shape="760.961024,340.737258 777.091820,325.435902 787.162804,335.988369 771.032006,351.289697 760.961024,340.737258">
        <param key="building" value="yes"/>
        <param key="height" value="36.5"/>
    </poly>
    <poly id="2900" type="building" color="255,230,230" fill="1" layer="-1.00" shape="743.013946,320.574066 757.336886,306.992071 765.573495,315.624753 751.250553,329.206727 743.013946,320.574066">
        <param key="building" value="yes"/>
        <param key="building:levels" value="6"/>
    </poly>
    <poly id="2905" type="building" color="255,230,230" fill="1" height="22.00" layer="-1.00" shape="780.023429,320.416423 794.671024,310.027523 801.960380,320.252833 787.313169,330.630600 780.023429,320.416423">
        <param key="building" value="yes"/>
        <param key="height" value="22.0"/>
    </poly>
    <poly id="2910" type="building" color="255,230,230" fill="1" height="19.00" layer="-1.00" shape="764.577554,302.940791 780.857385,291.405103 786.817427,299.749873 770.537231,311.296658 764.577554,302.940791">
        <param key="building" value="yes"/>
        <param key="height" value="19.0"/>
    </poly>
    <poly id="2915" type="building" color="255,230,230" fill="1" height="27.10" layer="-1.00" shape="780.817092,285.072945 795.998558,274.312577 804.369307,286.042907 789.187852,296.803253 780.817092,285.072945">
        <param key="building" value="yes"/>
        <param key="height" value="27.1"/>
    </poly>
    <poly id="2920" type="building" color="255,230,230" fill="1" height="9.20" layer="-1.00" shape="708.986037,480.392783 731.202507,482.085302 730.303297,493.770952 708.086873,492.078435 708.986037,480.392783">
        <param key="building" value="yes"/>
        <param key="height" value="9.2"/>
    </poly>
    <poly id="2925" type="building" color="255,230,230" fill="1" height="31.80" layer="-1.00" shape="755.224088,482.581337 772.188289,479.468938 775.394844,496.833482 758.423253,499.945621 755.224088,482.581337">
        <param key="building" value="yes"/>
        <param key="height" value="31.8"/>
    </poly>
    <poly id="2930" type="building" color="255,230,230" fill="1" layer="-1.00" shape="750.471609,456.486406 772.320862,452.492375 774.475803,464.147199 752.618779,468.152084 750.471609,456.486406">
        <param key="building" value="yes"/>
        <param key="building:levels" value="9"/>
    </poly>
    <poly id="2935" type="building" color="255,230,230" fill="1" height="20.10" layer="-1.00" shape="773.171286,446.468319 800.363449,441.485790 803.607107,459.074125 776.415022,464.056637 773.171286,446.468319">
        <param key="building" value="yes"/>
        <param key="height" value="20.1"/>
    </poly>
    <poly id="2940" type="building" color="255,230,230" fill="1" height="32.50" layer="-1.00" shape="759.587136,624.353355 758.644186,641.767526 747.650587,641.175377 748.593504,623.761205 759.587136,624.353355">
        <param key="building" value="yes"/>
        <param key="height" value="32.5"/>
    </poly>
    <poly id="2945" type="building" color="255,230,230" fill="1" height="39.90" layer="-1.00" shape="762.786899,644.132057 761.747704,663.300931 745.870642,662.444450 746.909784,643.275574 762.786899,644.132057">
        <param key="building" value="yes"/>
        <param key="height" value="39.9"/>
    </poly>
    <poly id="2950" type="building" color="255,230,230" fill="1" height="34.60" layer="-1.00" shape="724.937501,661.362408 721.439670,678.579430 710.271224,676.323668 713.769396,659.095527 724.937501,661.362408">
        <param key="building" value="yes"/>
        <param key="height" value="34.6"/>
    </poly>
    <poly id="2955" type="building" color="255,230,230" fill="1" height="19.00" layer="-1.00" shape="722.086787,681.037820 717.249843,704.863290 700.312603,701.434517 705.149104,677.620149 722.086787,681.037820">
        <param key="building" value="yes"/>
        <param key="height" value="19.0"/>
    </poly>
    <poly id="2960" type="building" color="255,230,230" fill="1" height="36.50" layer="-1.00" shape="755.500198,669.054512 751.162596,690.426736 741.177556,688.410972 745.522559,667.038991 755.500198,669.054512">
        <param key="building" value="yes"/>
        <param key="height" value="36.5"/>
    </poly>
    <poly id="2965" type="building" color="255,230,230" fill="1" layer="-1.00" shape="757.202431,581.882372 763.798777,569.742954 777.285506,577.027919 770.681700,589.167071 757.202431,581.882372">
        <param key="building" value="yes"/>
        <param key="building:levels" value="6"/>
    </poly>
    <poly id="2970" type="building" color="255,230,230" fill="1" height="12.90" layer="-1.00" shape="765.794935,566.850504 773.057984,553.487378 788.299661,561.732598 781.029146,575.095455 765.794935,566.850504">
        <param key="building" value="yes"/>
        <param key="height" value="12.9"/>
    </poly>
    <poly id="2975" type="building" color="255,230,230" fill="1" height="20.10" layer="-1.00" shape="774.989272,551.638611 784.935427,533.336676 799.679935,541.309304 789.733743,559.611214 774.989272,551.638611">
        <param key="building" value="yes"/>
        <param key="height" value="20.1"/>
    </poly>
    <poly id="2980" type="building" color="255,230,230" fill="1" height="21.80" layer="-1.00" shape="783.536632,531.086653 793.244372,513.232887 805.794797,520.019126 796.087027,537.872872 783.536632,531.086653">
        <param key="building" value="yes"/>
        <param key="height" value="21.8"/>
    </poly>
    <poly id="2985" type="building" color="255,230,230" fill="1" height="32.50" layer="-1.00" shape="793.879019,512.297375 801.968106,497.404390 815.505918,504.724532 807.416803,519.617500 793.879019,512.297375">
        <param key="building" value="yes"/>
        <param key="height" value="32.5"/>
    </poly>
    <poly id="2990" type="building" color="255,230,230" fill="1" height="33.90" layer="-1.00" shape="733.501454,571.861935 743.328023,553.789567 754.174431,559.650565 744.347836,577.722915 733.501454,571.861935">
        <param key="building" value="yes"/>
        <param key="height" value="33.9"/>
    </poly>
    <poly id="2995" type="building" color="255,230,230" fill="1" height="38.20" layer="-1.00" shape="744.135572,553.026757 753.224105,536.309239 762.578160,541.374622 753.497043,558.092376 744.135572,553.026757">
        <param key="building" value="yes"/>
        <param key="height" value="38.2"/>
    </poly>
    <poly id="3000" type="building" color="255,230,230" fill="1" layer="-1.00" shape="748.335951,531.750051 755.464322,518.627152 770.033376,526.504790 762.904978,539.627672 748.335951,531.750051">
        <param key="building" value="yes"/>
        <param key="building:levels" value="3"/>
    </poly>
    <poly id="3005" type="building" color="255,230,230" fill="1" height="28.90" layer="-1.00" shape="756.878700,606.571640 776.148036,605.762017 776.788987,621.026460 757.520075,621.824966 756.878700,606.571640">
        <param key="building" value="yes"/>
        <param key="height" value="28.9"/>
    </poly>
    <poly id="3010" type="building" color="255,230,230" fill="1" layer="-1.00" shape="777.277899,605.822262 800.902010,604.836496 801.430643,617.460259 777.814022,618.446272 777.277899,605.822262">
        <param key="building" value="yes"/>
        <param key="building:levels" value="9"/>
    </poly>
    <poly id="3015" type="building" color="255,230,230" fill="1" height="27.40" layer="-1.00" shape="804.090953,603.897878 824.575363,603.051397 825.058757,614.583276 804.574014,615.440867 804.090953,603.897878">
        <param key="building" value="yes"/>
        <param key="height" value="27.4"/>
    </poly>
    <poly id="3020" type="building" color="255,230,230" fill="1" height="26.10" layer="-1.00" shape="828.124111,603.371028 847.721138,602.561540 848.227806,614.728400 828.630820,615.537885 828.124111,603.371028">
        <param key="building" value="yes"/>
        <param key="height" value="26.1"/>
    </poly>
    <poly id="3025" type="building" color="255,230,230" fill="1" height="39.10" layer="-1.00" shape="848.771953,601.651160 869.629421,600.784009 870.269004,616.081810 849.419029,616.949207 848.771953,601.651160">
        <param key="building" value="yes"/>
        <param key="height" value="39.1"/>
    </poly>
    <poly id="3030" type="building" color="255,230,230" fill="1" height="13.30" layer="-1.00" shape="798.250946,575.830349 821.942133,574.846918 822.567425,589.688050 798.876298,590.671477 798.250946,575.830349">
        <param key="building" value="yes"/>
        <param key="height" value="13.3"/>
    </poly>
    <poly id="3035" type="building" color="255,230,230" fill="1" layer="-1.00" shape="824.621370,572.900935 843.629381,572.116121 844.346484,589.096578 825.338155,589.892502 824.621370,572.900935">
        <param key="building" value="yes"/>
        <param key="building:levels" value="3"/>
    </poly>
    <poly id="3040" type="building" color="255,230,230" fill="1" layer="-1.00" shape="846.287501,571.905125 870.142741,570.916283 870.867538,588.108406 847.004931,589.096992 846.287501,571.905125">
        <param key="building" value="yes"/>
        <param key="building:levels" value="10"/>
    </poly>
    <poly id="3045" type="building" color="255,230,230" fill="1" height="13.70" layer="-1.00" shape="731.800219,770.207029 737.300480,785.568080 722.521412,790.823460 717.013681,775.462175 731.800219,770.207029">
        <param key="building" value="yes"/>
        <param key="height" value="13.7"/>
    </poly>
    <poly id="3050" type="building" color="255,230,230" fill="1" height="14.80" layer="-1.00" shape="739.904105,788.303651 745.431085,803.754620 731.850383,808.582966 726.322999,793.143124 739.904105,788.303651">
        <param key="building" value="yes"/>
        <param key="height" value="14.8"/>
    </poly>
    <poly id="3055" type="building" color="255,230,230" fill="1" height="11.70" layer="-1.00" shape="745.177911,805.526300 750.297442,819.806452 736.678835,824.655763 731.567088,810.364760 745.177911,805.526300">
        <param key="building" value="yes"/>
        <param key="height" value="11.7"/>
    </poly>
    <poly id="3060" type="building" color="255,230,230" fill="1" layer="-1.00" shape="747.419834,736.852903 752.668054,751.515670 741.777726,755.388597 736.529109,740.736954 747.419834,736.852903">
        <param key="building" value="yes"/>
        <param key="building:levels" value="5"/>
    </poly>
    <poly id="3065" type="building" color="255,230,230" fill="1" layer="-1.00" shape="756.040849,751.528939 760.554111,764.130909 746.370041,769.183715 741.856754,756.581757 756.040849,751.528939">
        <param key="building" value="yes"/>
        <param key="building:levels" value="4"/>
    </poly>
    <poly id="3070" type="building" color="255,230,230" fill="1" layer="-1.00" shape="762.164196,703.180101 780.750711,704.951084 779.165914,721.520335 760.586891,719.749605 762.164196,703.180101">
        <param key="building" value="yes"/>
        <param key="building:levels" value="11"/>
    </poly>
    <poly id="3075" type="building" color="255,230,230" fill="1" height="25.60" layer="-1.00" shape="772.060926,804.371882 774.012660,786.190543 789.749777,787.876883 787.797992,806.058218 772.060926,804.371882">
        <param key="building" value="yes"/>
        <param key="height" value="25.6"/>
    </poly>
    <poly id="3080" type="building" color="255,230,230" fill="1" layer="-1.00" shape="757.511084,852.637644 759.020998,868.632260 744.178392,870.024646 742.668438,854.030035 757.511084,852.637644">
        <param key="building" value="yes"/>
        <param key="building:levels" value="12"/>
    </poly>
    <poly id="3085" type="building" color="255,230,230" fill="1" height="33.50" layer="-1.00" shape="761.858000,881.255759 765.749174,901.502779 755.032338,903.545675 751.140755,883.309777 761.858000,881.255759">
        <param key="building" value="yes"/>
        <param key="height" value="33.5"/>
    </poly>
    <poly id="3090" type="building" color="255,230,230" fill="1" layer="-1.00" shape="703.887371,980.087820 712.693204,992.800688 700.443769,1001.234220 691.638298,988.510257 703.887371,980.087820">
        <param key="building" value="yes"/>
        <param key="building:levels" value="12"/>
    </poly>
    <poly id="3095" type="building" color="255,230,230" fill="1" height="25.80" layer="-1.00" shape="724.450454,959.806237 736.082358,976.608462 722.674294,985.837459 711.042374,969.035262 724.450454,959.806237">
        <param key="building" value="yes"/>
        <param key="height" value="25.8"/>
    </poly>
    <poly id="3100" type="building" color="255,230,230" fill="1" height="34.60" layer="-1.00" shape="734.142513,979.380421 747.642273,998.871260 736.772276,1006.360868 723.272874,986.858942 734.142513,979.380421">
        <param key="building" value="yes"/>
        <param key="height" value="34.6"/>
    </poly>
    <poly id="3105" type="building" color="255,230,230" fill="1" layer="-1.00" shape="734.133706,945.979272 755.507614,937.908241 760.918165,952.164822 739.551737,960.236082 734.133706,945.979272">
        <param key="building" value="yes"/>
        <param key="building:levels" value="4"/>
    </poly>
    <poly id="3110" type="building" color="255,230,230" fill="1" layer="-1.00" shape="698.256921,924.523468 719.509974,916.503870 723.867504,927.976837 702.614111,936.007532 698.256921,924.523468">
        <param key="building" value="yes"/>
        <param key="building:levels" value="10"/>
    </poly>
    <poly id="3115" type="building" color="255,230,230" fill="1" height="30.80" layer="-1.00" shape="720.973600,915.051039 744.142839,906.294862 748.459441,917.655212 725.290612,926.400256 720.973600,915.051039">
        <param key="building" value="yes"/>
        <param key="height" value="30.8"/>
    </poly>
    <poly id="3120" type="building" color="255,230,230" fill="1" layer="-1.00" shape="771.692908,1050.693660 790.877396,1056.790699 787.597856,1067.072278 768.413400,1060.975250 771.692908,1050.693660">
        <param key="building" value="yes"/>
        <param key="building:levels" value="9"/>
    </poly>
    <poly id="3125" type="building" color="255,230,230" fill="1" layer="-1.00" shape="792.171546,1056.834225 817.706676,1064.947398 812.978926,1079.764250 787.436421,1071.650847 792.171546,1056.834225">
        <param key="building" value="yes"/>
        <param key="building:levels" value="8"/>
    </poly>
    <poly id="3130" type="building" color="255,230,230" fill="1" height="15.80" layer="-1.00" shape="774.868443,1024.019673 789.654590,1028.722653 786.100817,1039.851729 771.314698,1035.148757 774.868443,1024.019673">
        <param key="building" value="yes"/>
        <param key="height" value="15.8"/>
    </poly>
    <poly id="3135" type="building" color="255,230,230" fill="1" height="25.40" layer="-1.00" shape="792.724103,1031.106762 805.992637,1035.324822 802.496879,1046.277821 789.220931,1042.059518 792.724103,1031.106762">
        <param key="building" value="yes"/>
        <param key="height" value="25.4"/>
    </poly>
    <poly id="3140" type="building" color="255,230,230" fill="1" layer="-1.00" shape="844.163828,83.293397 858.076036,101.874754 848.818266,108.762030 834.906047,90.180695 844.163828,83.293397">
        <param key="building" value="yes"/>
        <param key="building:levels" value="12"/>
    </poly>
    <poly id="3145" type="building" color="255,230,230" fill="1" layer="-1.00" shape="845.489346,65.803095 857.190309,69.089443 852.760035,84.784139 841.059103,81.497799 845.489346,65.803095">
        <param key="building" value="yes"/>
        <param key="building:levels" value="9"/>
    </poly>
    <poly id="3150" type="building" color="255,230,230" fill="1" layer="-1.00" shape="859.336311,69.940456 884.287659,76.943647 880.204552,91.392744 855.253639,84.378455 859.336311,69.940456">
        <param key="building" value="yes"/>
        <param key="building:levels" value="4"/>
    </poly>
    <poly id="3155" type="building" color="255,230,230" fill="1" height="11.20" layer="-1.00" shape="886.409094,77.860601 902.890800,82.487245 899.103155,95.900409 882.621486,91.273774 886.409094,77.860601">
        <param key="building" value="yes"/>
        <param key="height" value="11.2"/>
    </poly>
    <poly id="3160" type="building" color="255,230,230" fill="1" layer="-1.00" shape="821.575670,33.033336 834.338954,36.622385 830.753906,49.330321 817.982836,45.752143 821.575670,33.033336">
        <param key="building" value="yes"/>
        <param key="building:levels" value="10"/>
    </poly>
    <poly id="3165" type="building" color="255,230,230" fill="1" layer="-1.00" shape="836.993920,36.733923 852.634838,41.120740 849.168473,53.398737 833.527588,49.011929 836.993920,36.733923">
        <param key="building" value="yes"/>
        <param key="building:levels" value="8"/>
    </poly>
    <poly id="3170" type="building" color="255,230,230" fill="1" layer="-1.00" shape="854.522025,43.910129 871.026168,48.537429 867.821774,59.889628 851.318037,55.251223 854.522025,43.910129">
        <param key="building" value="yes"/>
        <param key="building:levels" value="9"/>
    </poly>
    <poly id="3175" type="building" color="255,230,230" fill="1" layer="-1.00" shape="873.476762,49.632342 888.615886,53.879994 885.513437,64.857324 870.381780,60.609930 873.476762,49.632342">
        <param key="building" value="yes"/>
        <param key="building:levels" value="6"/>
    </poly>
    <poly id="3180" type="building" color="255,230,230" fill="1" height="30.90" layer="-1.00" shape="893.358380,46.618355 906.040891,50.171472 901.297843,66.968236 888.615741,63.404015 893.358380,46.618355">
        <param key="building" value="yes"/>
        <param key="height" value="30.9"/>
    </poly>
    <poly id="3185" type="building" color="255,230,230" fill="1" height="21.50" layer="-1.00" shape="881.136811,127.439610 894.686691,117.158644 903.867180,129.172257 890.316936,139.464315 881.136811,127.439610">
        <param key="building" value="yes"/>
        <param key="height" value="21.5"/>
    </poly>
    <poly id="3190" type="building" color="255,230,230" fill="1" height="17.10" layer="-1.00" shape="894.964893,115.087403 913.864880,100.736255 923.565964,113.434987 904.665989,127.786103 894.964893,115.087403">
        <param key="building" value="yes"/>
        <param key="height" value="17.1"/>
    </poly>
    <poly id="3195" type="building" color="255,230,230" fill="1" layer="-1.00" shape="864.910953,108.346444 883.061680,94.570810 889.203373,102.610257 871.052654,116.385871 864.910953,108.346444">
        <param key="building" value="yes"/>
        <param key="building:levels" value="6"/>
    </poly>
    <poly id="3200" type="building" color="255,230,230" fill="1" height="21.70" layer="-1.00" shape="818.530354,308.727006 824.079389,323.533444 810.150441,328.717125 804.601002,313.921815 818.530354,308.727006">
        <param key="building" value="yes"/>
        <param key="height" value="21.7"/>
    </poly>
    <poly id="3205" type="building" color="255,230,230" fill="1" height="10.40" layer="-1.00" shape="850.385279,311.044503 856.542062,327.484719 841.972211,332.902669 835.807582,316.473333 850.385279,311.044503">
        <param key="building" value="yes"/>
        <param key="height" value="10.4"/>
    </poly>
    <poly id="3210" type="building" color="255,230,230" fill="1" height="16.80" layer="-1.00" shape="833.669198,346.397644 841.426013,371.725861 826.107349,376.384329 818.343037,351.055884 833.669198,346.397644">
        <param key="building" value="yes"/>
        <param key="height" value="16.8"/>
    </poly>
    <poly id="3215" type="building" color="255,230,230" fill="1" height="31.70" layer="-1.00" shape="859.900725,337.666906 863.429859,349.201101 849.495510,353.438776 845.958914,341.904341 859.900725,337.666906">
        <param key="building" value="yes"/>
        <param key="height" value="31.7"/>
    </poly>
    <poly id="3220" type="building" color="255,230,230" fill="1" layer="-1.00" shape="862.415398,352.571594 868.870319,373.650359 857.193002,377.207356 850.738418,356.117492 862.415398,352.571594">
        <param key="building" value="yes"/>
        <param key="building:levels" value="5"/>
    </poly>
    <poly id="3225" type="building" color="255,230,230" fill="1" height="39.40" layer="-1.00" shape="841.389470,288.011109 868.017380,281.452207 871.079998,293.794050 844.444701,300.352687 841.389470,288.011109">
        <param key="building" value="yes"/>
        <param key="height" value="39.4"/>
    </poly>
    <poly id="3230" type="building" color="255,230,230" fill="1" layer="-1.00" shape="869.709770,280.952826 892.042082,275.462293 896.258314,292.471464 873.925688,297.973093 869.709770,280.952826">
        <param key="building" value="yes"/>
        <param key="building:levels" value="9"/>
    </poly>
    <poly id="3235" type="building" color="255,230,230" fill="1" height="24.10" layer="-1.00" shape="894.261499,275.014028 917.322519,269.336708 921.165538,284.820180 898.097135,290.497233 894.261499,275.014028">
        <param key="building" value="yes"/>
        <param key="height" value="24.1"/>
    </poly>
    <poly id="3240" type="building" color="255,230,230" fill="1" layer="-1.00" shape="830.926382,257.674108 845.974800,253.974524 850.198628,270.983907 835.142437,274.694342 830.926382,257.674108">
        <param key="building" value="yes"/>
        <param key="building:levels" value="5"/>
    </poly>
    <poly id="3245" type="building" color="255,230,230" fill="1" height="27.30" layer="-1.00" shape="848.294812,254.742380 869.493488,249.525159 873.585301,266.029443 852.386306,271.257761 848.294812,254.742380">
        <param key="building" value="yes"/>
        <param key="height" value="27.3"/>
    </poly>
    <poly id="3250" type="building" color="255,230,230" fill="1" height="30.90" layer="-1.00" shape="873.401382,249.801254 898.369853,243.653960 902.015585,258.363069 877.047171,264.510346 873.401382,249.801254">
        <param key="building" value="yes"/>
        <param key="height" value="30.9"/>
    </poly>
    <poly id="3255" type="building" color="255,230,230" fill="1" height="8.40" layer="-1.00" shape="900.908911,240.345890 912.961338,237.380148 917.164541,254.333266 905.111771,257.310112 900.908911,240.345890">
        <param key="building" value="yes"/>
        <param key="height" value="8.4"/>
    </poly>
    <poly id="3260" type="building" color="255,230,230" fill="1" layer="-1.00" shape="840.053304,408.774443 831.874301,421.906422 818.414945,413.576407 826.601364,400.444659 840.053304,408.774443">
        <param key="building" value="yes"/>
        <param key="building:levels" value="9"/>
    </poly>
    <poly id="3265" type="building" color="255,230,230" fill="1" height="33.00" layer="-1.00" shape="829.516569,424.697684 822.581285,435.835410 810.304184,428.223872 817.239451,417.086131 829.516569,424.697684">
        <param key="building" value="yes"/>
        <param key="height" value="33.0"/>
    </poly>
    <poly id="3270" type="building" color="255,230,230" fill="1" layer="-1.00" shape="859.557824,430.659298 847.435324,450.111803 835.026636,442.429025 847.149479,422.965381 859.557824,430.659298">
        <param key="building" value="yes"/>
        <param key="building:levels" value="8"/>
    </poly>
    <poly id="3275" type="building" color="255,230,230" fill="1" height="37.00" layer="-1.00" shape="842.436809,449.276101 834.526081,461.960924 825.290700,456.242974 833.194349,443.546775 842.436809,449.276101">
        <param key="building" value="yes"/>
        <param key="height" value="37.0"/>
    </poly>
    <poly id="3280" type="building" color="255,230,230" fill="1" layer="-1.00" shape="877.852101,411.481195 904.223657,419.166541 900.891384,430.558924 874.519878,422.873592 877.852101,411.481195">
        <param key="building" value="yes"/>
        <param key="building:levels" value="7"/>
    </poly>
    <poly id="3285" type="building" color="255,230,230" fill="1" height="24.20" layer="-1.00" shape="885.424942,383.831436 897.165366,387.252750 893.303896,400.429778 881.563498,397.008471 885.424942,383.831436">
        <param key="building" value="yes"/>
        <param key="height" value="24.2"/>
    </poly>
    <poly id="3290" type="building" color="255,230,230" fill="1" layer="-1.00" shape="913.667035,420.251988 931.247684,419.853328 931.490804,430.553799 913.910562,430.941344 913.667035,420.251988">
        <param key="building" value="yes"/>
        <param key="building:levels" value="13"/>
    </poly>
    <poly id="3295" type="building" color="255,230,230" fill="1" height="34.50" layer="-1.00" shape="915.691976,388.621552 943.713533,387.995682 944.101625,405.009596 916.080150,405.635461 915.691976,388.621552">
        <param key="building" value="yes"/>
        <param key="height" value="34.5"/>
    </poly>
    <poly id="3300" type="building" color="255,230,230" fill="1" height="35.20" layer="-1.00" shape="947.235275,394.211364 960.478569,393.911601 960.714992,404.367074 947.471722,404.666835 947.235275,394.211364">
        <param key="building" value="yes"/>
        <param key="height" value="35.2"/>
    </poly>
    <poly id="3305" type="building" color="255,230,230" fill="1" height="14.40" layer="-1.00" shape="827.924285,491.746245 838.830422,503.139132 830.814250,510.769114 819.908114,499.376243 827.924285,491.746245">
        <param key="building" value="yes"/>
        <param key="height" value="14.4"/>
    </poly>
    <poly id="3310" type="building" color="255,230,230" fill="1" height="28.70" layer="-1.00" shape="849.422100,511.038964 867.810040,518.288733 862.040888,532.836881 843.652617,525.598242 849.422100,511.038964">
        <param key="building" value="yes"/>
        <param key="height" value="28.7"/>
    </poly>
    <poly id="3315" type="building" color="255,230,230" fill="1" height="27.70" layer="-1.00" shape="870.186789,519.358921 885.848333,525.526801 881.510923,536.473705 865.849780,530.294723 870.186789,519.358921">
        <param key="building" value="yes"/>
        <param key="height" value="27.7"/>
    </poly>
    <poly id="3320" type="building" color="255,230,230" fill="1" height="18.30" layer="-1.00" shape="860.580949,484.589048 871.788778,489.004891 866.263308,502.949293 855.055503,498.533459 860.580949,484.589048">
        <param key="building" value="yes"/>
        <param key="height" value="18.3"/>
    </poly>
    <poly id="3325" type="building" color="255,230,230" fill="1" layer="-1.00" shape="872.873248,489.308403 884.661587,493.955200 879.591895,506.746673 867.803579,502.099886 872.873248,489.308403">
        <param key="building" value="yes"/>
        <param key="building:levels" value="8"/>
    </poly>
    <poly id="3330" type="building" color="255,230,230" fill="1" height="17.20" layer="-1.00" shape="869.259887,568.383186 871.340772,547.257765 886.081472,548.699411 884.000532,569.824829 869.259887,568.383186">
        <param key="building" value="yes"/>
        <param key="height" value="17.2"/>
    </poly>
    <poly id="3335" type="building" color="255,230,230" fill="1" height="8.50" layer="-1.00" shape="925.571587,601.141987 944.304528,601.227226 944.256872,611.272596 925.524337,611.176242 925.571587,601.141987">
        <param key="building" value="yes"/>
        <param key="height" value="8.5"/>
    </poly>
    <poly id="3340" type="building" color="255,230,230" fill="1" height="20.00" layer="-1.00" shape="947.253149,600.792403 972.976965,600.923875 972.928510,610.991474 947.204740,610.860001 947.253149,600.792403">
        <param key="building" value="yes"/>
        <param key="height" value="20.0"/>
    </poly>
    <poly id="3345" type="building" color="255,230,230" fill="1" height="24.30" layer="-1.00" shape="916.431067,574.910323 944.202387,575.054926 944.136027,587.647570 916.372207,587.503216 916.431067,574.910323">
        <param key="building" value="yes"/>
        <param key="height" value="24.3"/>
    </poly>
    <poly id="3350" type="building" color="255,230,230" fill="1" layer="-1.00" shape="948.062153,572.992961 962.141778,573.055161 962.071626,587.750535 947.992412,587.677221 948.062153,572.992961">
        <param key="building" value="yes"/>
        <param key="building:levels" value="4"/>
    </poly>
    <poly id="3355" type="building" color="255,230,230" fill="1" layer="-1.00" shape="892.927216,621.450376 900.302532,648.356937 888.796520,651.485681 881.421156,624.579136 892.927216,621.450376">
        <param key="building" value="yes"/>
        <param key="building:levels" value="8"/>
    </poly>
    <poly id="3360" type="building" color="255,230,230" fill="1" layer="-1.00" shape="900.243659,650.991868 905.304572,669.442528 890.378717,673.513184 885.318136,655.051425 900.243659,650.991868">
        <param key="building" value="yes"/>
        <param key="building:levels" value="7"/>
    </poly>
    <poly id="3365" type="building" color="255,230,230" fill="1" height="37.80" layer="-1.00" shape="908.419915,672.239900 914.482389,694.340293 901.660951,697.836412 895.598433,675.736033 908.419915,672.239900">
        <param key="building" value="yes"/>
        <param key="height" value="37.8"/>
    </poly>
    <poly id="3370" type="building" color="255,230,230" fill="1" height="19.70" layer="-1.00" shape="924.854106,617.373242 931.765085,642.584168 914.937832,647.169341 908.026789,621.958437 924.854106,617.373242">
        <param key="building" value="yes"/>
        <param key="height" value="19.7"/>
    </poly>
    <poly id="3375" type="building" color="255,230,230" fill="1" layer="-1.00" shape="933.222423,645.526028 940.120313,670.680898 923.037618,675.335329 916.140036,650.169368 933.222423,645.526028">
        <param key="building" value="yes"/>
        <param key="building:levels" value="8"/>
    </poly>
    <poly id="3380" type="building" color="255,230,230" fill="1" height="9.60" layer="-1.00" shape="792.404987,759.850263 801.403394,783.006109 791.648519,786.772486 782.650081,763.616656 792.404987,759.850263">
        <param key="building" value="yes"/>
        <param key="height" value="9.6"/>
    </poly>
    <poly id="3385" type="building" color="255,230,230" fill="1" layer="-1.00" shape="809.022937,802.655349 813.566685,814.346048 798.379903,820.210588 793.836130,808.519901 809.022937,802.655349">
        <param key="building" value="yes"/>
        <param key="building:levels" value="6"/>
    </poly>
    <poly id="3390" type="building" color="255,230,230" fill="1" layer="-1.00" shape="816.226349,741.247323 822.866755,758.349124 809.942997,763.344032 803.295123,746.241996 816.226349,741.247323">
        <param key="building" value="yes"/>
        <param key="building:levels" value="11"/>
    </poly>
    <poly id="3395" type="building" color="255,230,230" fill="1" layer="-1.00" shape="825.183559,761.420000 832.277061,779.660804 818.297068,785.065211 811.203905,766.813312 825.183559,761.420000">
        <param key="building" value="yes"/>
        <param key="building:levels" value="9"/>
    </poly>
    <poly id="3400" type="building" color="255,230,230" fill="1" layer="-1.00" shape="831.663987,782.833403 838.537739,800.521642 825.954000,805.372181 819.080217,787.683958 831.663987,782.833403">
        <param key="building" value="yes"/>
        <param key="building:levels" value="12"/>
    </poly>
    <poly id="3405" type="building" color="255,230,230" fill="1" height="20.80" layer="-1.00" shape="839.374336,801.551143 846.193394,819.092914 833.488810,823.994999 826.677160,806.453495 839.374336,801.551143">
        <param key="building" value="yes"/>
        <param key="height" value="20.8"/>
    </poly>
    <poly id="3410" type="building" color="255,230,230" fill="1" height="12.30" layer="-1.00" shape="821.098155,731.230705 832.964204,728.903907 836.360803,746.141392 824.494787,748.468181 821.098155,731.230705">
        <param key="building" value="yes"/>
        <param key="height" value="12.3"/>
    </poly>
    <poly id="3415" type="building" color="255,230,230" fill="1" height="19.70" layer="-1.00" shape="836.526408,728.378409 850.978422,725.548945 853.910505,740.434313 839.458526,743.263769 836.526408,728.378409">
        <param key="building" value="yes"/>
        <param key="height" value="19.7"/>
    </poly>
    <poly id="3420" type="building" color="255,230,230" fill="1" height="33.00" layer="-1.00" shape="854.793112,725.265602 876.433604,721.031350 879.639096,737.305584 857.998661,741.539822 854.793112,725.265602">
        <param key="building" value="yes"/>
        <param key="height" value="33.0"/>
    </poly>
    <poly id="3425" type="building" color="255,230,230" fill="1" layer="-1.00" shape="878.231899,718.265795 903.320513,713.357692 905.635688,725.106995 880.546748,730.026200 878.231899,718.265795">
        <param key="building" value="yes"/>
        <param key="building:levels" value="12"/>
    </poly>
    <poly id="3430" type="building" color="255,230,230" fill="1" height="10.60" layer="-1.00" shape="811.517946,706.553225 828.241313,703.277161 830.270154,713.581512 813.546816,716.857569 811.517946,706.553225">
        <param key="building" value="yes"/>
        <param key="height" value="10.6"/>
    </poly>
    <poly id="3435" type="building" color="255,230,230" fill="1" layer="-1.00" shape="830.571853,697.970467 849.251561,694.315218 852.310002,709.872406 833.637779,713.527894 830.571853,697.970467">
        <param key="building" value="yes"/>
        <param key="building:levels" value="10"/>
    </poly>
    <poly id="3440" type="building" color="255,230,230" fill="1" height="13.40" layer="-1.00" shape="852.408318,698.538107 867.302630,695.623422 869.662477,707.596732 854.768194,710.511411 852.408318,698.538107">
        <param key="building" value="yes"/>
        <param key="height" value="13.4"/>
    </poly>
    <poly id="3445" type="building" color="255,230,230" fill="1" layer="-1.00" shape="869.073537,692.122612 895.990993,686.864329 898.701172,700.596258 871.775965,705.865391 869.073537,692.122612">
        <param key="building" value="yes"/>
        <param key="building:levels" value="10"/>
    </poly>
    <poly id="3450" type="building" color="255,230,230" fill="1" height="15.70" layer="-1.00" shape="812.502059,848.434316 798.183489,871.217633 786.755191,864.079680 801.066291,841.296085 812.502059,848.434316">
        <param key="building" value="yes"/>
        <param key="height" value="15.7"/>
    </poly>
    <poly id="3455" type="building" color="255,230,230" fill="1" height="20.80" layer="-1.00" shape="832.533822,859.911658 819.237817,881.071518 810.668395,875.720859 823.972190,854.550116 832.533822,859.911658">
        <param key="building" value="yes"/>
        <param key="height" value="20.8"/>
    </poly>
    <poly id="3460" type="building" color="255,230,230" fill="1" height="28.20" layer="-1.00" shape="818.613465,885.022573 805.758377,905.474086 796.882948,899.924009 809.738013,879.472477 818.613465,885.022573">
        <param key="building" value="yes"/>
        <param key="height" value="28.2"/>
    </poly>
    <poly id="3465" type="building" color="255,230,230" fill="1" height="8.80" layer="-1.00" shape="861.952923,848.662501 872.315515,864.899373 862.226281,871.302415 851.863675,855.065560 861.952923,848.662501">
        <param key="building" value="yes"/>
        <param key="height" value="8.8"/>
    </poly>
    <poly id="3470" type="building" color="255,230,230" fill="1" layer="-1.00" shape="852.136117,883.046023 859.368743,905.775423 845.912107,910.017975 838.686499,887.299957 852.136117,883.046023">
        <param key="building" value="yes"/>
        <param key="building:levels" value="12"/>
    </poly>
    <poly id="3475" type="building" color="255,230,230" fill="1" layer="-1.00" shape="876.053614,874.193144 883.663418,898.103523 873.179093,901.422413 865.569253,877.512049 876.053614,874.193144">
        <param key="building" value="yes"/>
        <param key="building:levels" value="13"/>
    </poly>
    <poly id="3480" type="building" color="255,230,230" fill="1" layer="-1.00" shape="885.274526,899.793286 889.725368,913.795189 877.088794,917.787108 872.637927,903.785215 885.274526,899.793286">
        <param key="building" value="yes"/>
        <param key="building:levels" value="4"/>
    </poly>
    <poly id="3485" type="building" color="255,230,230" fill="1" layer="-1.00" shape="777.565416,930.316459 804.147087,933.012887 803.125273,943.025485 776.551087,940.329311 777.565416,930.316459">
        <param key="building" value="yes"/>
        <param key="building:levels" value="8"/>
    </poly>
    <poly id="3490" type="building" color="255,230,230" fill="1" height="30.50" layer="-1.00" shape="807.341231,933.242708 827.822842,935.322408 826.635213,946.942728 806.153271,944.874144 807.341231,933.242708">
        <param key="building" value="yes"/>
        <param key="height" value="30.5"/>
    </poly>
    <poly id="3495" type="building" color="255,230,230" fill="1" layer="-1.00" shape="829.911252,936.104736 851.639782,938.304351 849.992366,954.515452 828.263898,952.315842 829.911252,936.104736">
        <param key="building" value="yes"/>
        <param key="building:levels" value="6"/>
    </poly>
    <poly id="350" type="building" color="255,230,230" fill="1" height="10.50" layer="-1.00" shape="54.428486,85.849113 59.517599,106.669616 42.856683,110.717789 37.760077,89.897053 54.428486,85.849113">
        <param key="building" value="yes"/>
        <param key="height" value="10.5"/>
    </poly>
    <poly id="3500" type="building" color="255,230,230" fill="1" layer="-1.00" shape="845.839395,1035.686111 851.103599,1020.420026 863.286221,1024.601687 858.014549,1039.867511 845.839395,1035.686111">
        <param key="building" value="yes"/>
        <param key="building:levels" value="5"/>
    </poly>
    <poly id="3505" type="building" color="255,230,230" fill="1" layer="-1.00" shape="850.371529,1017.391319 858.539872,993.711389 870.892121,997.943274 862.723729,1021.623188 850.371529,1017.391319">
        <param key="building" value="yes"/>
        <param key="building:levels" value="13"/>
    </poly>
    <poly id="3510" type="building" color="255,230,230" fill="1" height="30.20" layer="-1.00" shape="858.901987,992.243785 865.717484,972.479280 877.443924,976.500976 870.620951,996.265218 858.901987,992.243785">
        <param key="building" value="yes"/>
        <param key="height" value="30.2"/>
    </poly>
    <poly id="3515" type="building" color="255,230,230" fill="1" height="32.40" layer="-1.00" shape="868.662243,969.718920 874.239851,953.551046 884.545419,957.091024 878.967784,973.258889 868.662243,969.718920">
        <param key="building" value="yes"/>
        <param key="height" value="32.4"/>
    </poly>
    <poly id="3520" type="building" color="255,230,230" fill="1" height="25.90" layer="-1.00" shape="816.187161,1033.086446 822.176833,1015.730761 834.661437,1020.011527 828.671357,1037.378313 816.187161,1033.086446">
        <param key="building" value="yes"/>
        <param key="height" value="25.9"/>
    </poly>
    <poly id="3525" type="building" color="255,230,230" fill="1" height="20.80" layer="-1.00" shape="823.784219,1013.103414 829.419713,996.759433 842.471078,1001.237297 836.835549,1017.581267 823.784219,1013.103414">
        <param key="building" value="yes"/>
        <param key="height" value="20.8"/>
    </poly>
    <poly id="3530" type="building" color="255,230,230" fill="1" layer="-1.00" shape="827.499755,994.069062 834.463601,973.875594 849.995739,979.204634 843.031842,999.398085 827.499755,994.069062">
        <param key="building" value="yes"/>
        <param key="building:levels" value="4"/>
    </poly>
    <poly id="3535" type="building" color="255,230,230" fill="1" layer="-1.00" shape="858.076842,1061.254195 885.307209,1055.939733 887.431248,1066.725756 860.193118,1072.051070 858.076842,1061.254195">
        <param key="building" value="yes"/>
        <param key="building:levels" value="4"/>
    </poly>
    <poly id="3540" type="building" color="255,230,230" fill="1" layer="-1.00" shape="889.506985,1057.482958 907.075844,1054.057613 909.904614,1068.461134 892.343234,1071.886719 889.506985,1057.482958">
        <param key="building" value="yes"/>
        <param key="building:levels" value="9"/>
    </poly>
    <poly id="3545" type="building" color="255,230,230" fill="1" height="31.60" layer="-1.00" shape="910.363915,1052.821995 928.554993,1049.273013 930.715726,1060.293943 912.524681,1063.842917 910.363915,1052.821995">
        <param key="building" value="yes"/>
        <param key="height" value="31.6"/>
    </poly>
    <poly id="355" type="building" color="255,230,230" fill="1" height="31.70" layer="-1.00" shape="59.616426,110.611567 64.319834,129.828125 54.160927,132.302755 49.457489,113.086206 59.616426,110.611567">
        <param key="building" value="yes"/>
        <param key="height" value="31.7"/>
    </poly>
    <poly id="3550" type="building" color="255,230,230" fill="1" height="38.10" layer="-1.00" shape="930.890722,1047.793955 953.953724,1043.296407 957.125658,1059.447200 934.070154,1063.944985 930.890722,1047.793955">
        <param key="building" value="yes"/>
        <param key="height" value="38.1"/>
    </poly>
    <poly id="3555" type="building" color="255,230,230" fill="1" layer="-1.00" shape="957.120058,1042.802174 973.062319,1039.700564 975.109299,1050.116869 959.167065,1053.218473 957.120058,1042.802174">
        <param key="building" value="yes"/>
        <param key="building:levels" value="10"/>
    </poly>
    <poly id="3560" type="building" color="255,230,230" fill="1" layer="-1.00" shape="868.753947,1035.377811 891.802059,1030.879512 893.791974,1041.004576 870.736463,1045.502616 868.753947,1035.377811">
        <param key="building" value="yes"/>
        <param key="building:levels" value="4"/>
    </poly>
    <poly id="3565" type="building" color="255,230,230" fill="1" layer="-1.00" shape="892.245959,1025.653999 914.514629,1021.307579 917.655861,1037.268163 895.379811,1041.614320 892.245959,1025.653999">
        <param key="building" value="yes"/>
        <param key="building:levels" value="5"/>
    </poly>
    <poly id="3570" type="building" color="255,230,230" fill="1" layer="-1.00" shape="918.367705,1025.409314 941.782973,1020.845684 944.065187,1032.460398 920.649963,1037.024017 918.367705,1025.409314">
        <param key="building" value="yes"/>
        <param key="building:levels" value="6"/>
    </poly>
    <poly id="3575" type="building" color="255,230,230" fill="1" height="31.30" layer="-1.00" shape="945.171105,1017.744246 967.057542,1013.474170 969.447818,1025.637720 947.561425,1029.907785 945.171105,1017.744246">
        <param key="building" value="yes"/>
        <param key="height" value="31.3"/>
    </poly>
    <poly id="3580" type="building" color="255,230,230" fill="1" height="31.30" layer="-1.00" shape="952.736901,87.324233 961.058038,101.856926 952.243094,106.867489 943.929383,92.335060 952.736901,87.324233">
        <param key="building" value="yes"/>
        <param key="height" value="31.3"/>
    </poly>
    <poly id="3585" type="building" color="255,230,230" fill="1" height="25.90" layer="-1.00" shape="969.131188,101.627933 979.372357,119.518632 964.749252,127.827329 954.508056,109.936657 969.131188,101.627933">
        <param key="building" value="yes"/>
        <param key="height" value="25.9"/>
    </poly>
    <poly id="3590" type="building" color="255,230,230" fill="1" height="13.50" layer="-1.00" shape="951.029131,140.950717 967.888452,159.798440 957.593601,168.953766 940.734278,150.106073 951.029131,140.950717">
        <param key="building" value="yes"/>
        <param key="height" value="13.5"/>
    </poly>
    <poly id="3595" type="building" color="255,230,230" fill="1" height="39.30" layer="-1.00" shape="968.647335,161.147999 977.130684,170.634884 967.426949,179.264903 958.943600,169.778032 968.647335,161.147999">
        <param key="building" value="yes"/>
        <param key="height" value="39.3"/>
    </poly>
    <poly id="360" type="building" color="255,230,230" fill="1" layer="-1.00" shape="66.349131,130.385648 70.855389,148.816784 58.902260,151.720850 54.388156,133.300589 66.349131,130.385648">
        <param key="building" value="yes"/>
        <param key="building:levels" value="11"/>
    </poly>
    <poly id="3600" type="building" color="255,230,230" fill="1" layer="-1.00" shape="997.051566,135.690367 1007.838981,147.747123 994.473125,159.636200 983.685709,147.579468 997.051566,135.690367">
        <param key="building" value="yes"/>
        <param key="building:levels" value="13"/>
    </poly>
    <poly id="3605" type="building" color="255,230,230" fill="1" height="27.60" layer="-1.00" shape="954.524677,59.869284 973.949178,58.931921 974.622052,72.795570 955.197598,73.732930 954.524677,59.869284">
        <param key="building" value="yes"/>
        <param key="height" value="27.6"/>
    </poly>
    <poly id="3610" type="building" color="255,230,230" fill="1" layer="-1.00" shape="976.630150,59.155662 989.117361,58.552318 989.769088,71.936833 977.281906,72.540174 976.630150,59.155662">
        <param key="building" value="yes"/>
        <param key="building:levels" value="10"/>
    </poly>
    <poly id="3615" type="building" color="255,230,230" fill="1" height="30.40" layer="-1.00" shape="1002.734542,85.224004 1017.986033,78.828003 1023.193507,91.164254 1007.949480,97.560490 1002.734542,85.224004">
        <param key="building" value="yes"/>
        <param key="height" value="30.4"/>
    </poly>
    <poly id="3620" type="building" color="255,230,230" fill="1" height="9.10" layer="-1.00" shape="1021.267650,77.358548 1042.486862,68.459833 1049.143097,84.216128 1027.923929,93.114818 1021.267650,77.358548">
        <param key="building" value="yes"/>
        <param key="height" value="9.1"/>
    </poly>
    <poly id="3625" type="building" color="255,230,230" fill="1" height="10.60" layer="-1.00" shape="990.062360,57.248979 1001.763728,52.335621 1007.888446,66.850087 996.187475,71.752317 990.062360,57.248979">
        <param key="building" value="yes"/>
        <param key="height" value="10.6"/>
    </poly>
    <poly id="3630" type="building" color="255,230,230" fill="1" height="30.20" layer="-1.00" shape="1005.621663,55.870098 1025.261862,47.641371 1029.565564,57.844347 1009.932456,66.084423 1005.621663,55.870098">
        <param key="building" value="yes"/>
        <param key="height" value="30.2"/>
    </poly>
    <poly id="3635" type="building" color="255,230,230" fill="1" height="13.20" layer="-1.00" shape="1026.145018,43.087100 1046.019643,34.755069 1052.027167,48.987486 1032.152205,57.330609 1026.145018,43.087100">
        <param key="building" value="yes"/>
        <param key="height" value="13.2"/>
    </poly>
    <poly id="3640" type="building" color="255,230,230" fill="1" height="33.10" layer="-1.00" shape="967.748381,200.693677 957.968495,213.137436 948.593621,205.801312 958.373497,193.357537 967.748381,200.693677">
        <param key="building" value="yes"/>
        <param key="height" value="33.1"/>
    </poly>
    <poly id="3645" type="building" color="255,230,230" fill="1" layer="-1.00" shape="955.125150,214.421399 942.708398,230.203316 933.398614,222.925038 945.807915,207.142851 955.125150,214.421399">
        <param key="building" value="yes"/>
        <param key="building:levels" value="9"/>
    </poly>
    <poly id="365" type="building" color="255,230,230" fill="1" height="36.30" layer="-1.00" shape="82.520392,72.036874 88.141233,94.989180 72.478935,98.792571 66.865476,75.840531 82.520392,72.036874">
        <param key="building" value="yes"/>
        <param key="height" value="36.3"/>
    </poly>
    <poly id="3650" type="building" color="255,230,230" fill="1" height="13.90" layer="-1.00" shape="941.947247,233.126149 930.479225,247.716131 919.652909,239.251971 931.128356,224.662218 941.947247,233.126149">
        <param key="building" value="yes"/>
        <param key="height" value="13.9"/>
    </poly>
    <poly id="3655" type="building" color="255,230,230" fill="1" height="36.60" layer="-1.00" shape="995.867460,206.491115 980.065853,226.587259 970.945026,219.448791 986.746617,199.352623 995.867460,206.491115">
        <param key="building" value="yes"/>
        <param key="height" value="36.6"/>
    </poly>
    <poly id="3660" type="building" color="255,230,230" fill="1" height="35.00" layer="-1.00" shape="981.680204,231.726273 967.325892,249.979703 953.147098,238.899252 967.493948,220.645538 981.680204,231.726273">
        <param key="building" value="yes"/>
        <param key="height" value="35.0"/>
    </poly>
    <poly id="3665" type="building" color="255,230,230" fill="1" layer="-1.00" shape="1017.505739,188.004516 1030.686070,190.695720 1028.518896,201.315057 1015.330776,198.634721 1017.505739,188.004516">
        <param key="building" value="yes"/>
        <param key="building:levels" value="5"/>
    </poly>
    <poly id="3670" type="building" color="255,230,230" fill="1" layer="-1.00" shape="1033.994456,190.862731 1046.346871,193.370332 1042.841969,210.542475 1030.489591,208.034881 1033.994456,190.862731">
        <param key="building" value="yes"/>
        <param key="building:levels" value="3"/>
    </poly>
    <poly id="3675" type="building" color="255,230,230" fill="1" height="26.60" layer="-1.00" shape="1024.617216,159.927693 1038.323148,162.714488 1035.095257,178.516310 1021.389363,175.729521 1024.617216,159.927693">
        <param key="building" value="yes"/>
        <param key="height" value="26.6"/>
    </poly>
    <poly id="3680" type="building" color="255,230,230" fill="1" height="26.30" layer="-1.00" shape="1041.180249,161.686930 1053.222166,164.128457 1049.726544,181.245279 1037.684662,178.803758 1041.180249,161.686930">
        <param key="building" value="yes"/>
        <param key="height" value="26.3"/>
    </poly>
    <poly id="3685" type="building" color="255,230,230" fill="1" layer="-1.00" shape="1003.335555,218.480651 1002.402358,233.814543 991.536673,233.159521 992.462402,217.825377 1003.335555,218.480651">
        <param key="building" value="yes"/>
        <param key="building:levels" value="8"/>
    </poly>
    <poly id="3690" type="building" color="255,230,230" fill="1" layer="-1.00" shape="1000.330667,237.616731 999.431433,252.384329 984.909311,251.506104 985.801069,236.738254 1000.330667,237.616731">
        <param key="building" value="yes"/>
        <param key="building:levels" value="10"/>
    </poly>
    <poly id="3695" type="building" color="255,230,230" fill="1" layer="-1.00" shape="959.845130,267.796909 984.151024,268.503690 983.828281,279.641294 959.522434,278.934513 959.845130,267.796909">
        <param key="building" value="yes"/>
        <param key="building:levels" value="11"/>
    </poly>
    <poly id="370" type="building" color="255,230,230" fill="1" layer="-1.00" shape="82.108878,100.327900 86.544089,118.434012 76.527978,120.868883 72.100178,102.763029 82.108878,100.327900">
        <param key="building" value="yes"/>
        <param key="building:levels" value="6"/>
    </poly>
    <poly id="3700" type="building" color="255,230,230" fill="1" layer="-1.00" shape="937.260901,452.277192 929.610468,464.080559 917.788051,456.461826 925.438467,444.658444 937.260901,452.277192">
        <param key="building" value="yes"/>
        <param key="building:levels" value="11"/>
    </poly>
    <poly id="3705" type="building" color="255,230,230" fill="1" layer="-1.00" shape="928.611936,465.649132 920.254684,478.541346 907.214753,470.147335 915.572358,457.243990 928.611936,465.649132">
        <param key="building" value="yes"/>
        <param key="building:levels" value="11"/>
    </poly>
    <poly id="3710" type="building" color="255,230,230" fill="1" height="39.20" layer="-1.00" shape="917.326415,481.246617 905.693897,499.191203 896.254895,493.110240 907.887393,475.165636 917.326415,481.246617">
        <param key="building" value="yes"/>
        <param key="height" value="39.2"/>
    </poly>
    <poly id="3715" type="building" color="255,230,230" fill="1" height="12.00" layer="-1.00" shape="977.051141,444.926777 962.182048,467.869257 949.681744,459.815970 964.558241,436.873709 977.051141,444.926777">
        <param key="building" value="yes"/>
        <param key="height" value="12.0"/>
    </poly>
    <poly id="3720" type="building" color="255,230,230" fill="1" height="38.20" layer="-1.00" shape="960.445981,469.446381 947.792453,488.958701 936.152332,481.457323 948.798769,461.933613 960.445981,469.446381">
        <param key="building" value="yes"/>
        <param key="height" value="38.2"/>
    </poly>
    <poly id="3725" type="building" color="255,230,230" fill="1" height="10.80" layer="-1.00" shape="947.604240,493.002309 937.251791,508.976071 922.594295,499.526225 932.939278,483.552188 947.604240,493.002309">
        <param key="building" value="yes"/>
        <param key="height" value="10.8"/>
    </poly>
    <poly id="3730" type="building" color="255,230,230" fill="1" height="31.50" layer="-1.00" shape="933.463338,509.360386 922.852026,525.726002 910.220533,517.590498 920.832194,501.213746 933.463338,509.360386">
        <param key="building" value="yes"/>
        <param key="height" value="31.5"/>
    </poly>
    <poly id="3735" type="building" color="255,230,230" fill="1" layer="-1.00" shape="979.353771,394.658148 980.441283,375.401893 992.921233,376.100122 991.833305,395.367490 979.353771,394.658148">
        <param key="building" value="yes"/>
        <param key="building:levels" value="11"/>
    </poly>
    <poly id="3740" type="building" color="255,230,230" fill="1" height="38.40" layer="-1.00" shape="981.458142,371.519691 982.528494,352.552140 995.996701,353.317015 994.918866,372.284314 981.458142,371.519691">
        <param key="building" value="yes"/>
        <param key="height" value="38.4"/>
    </poly>
    <poly id="3745" type="building" color="255,230,230" fill="1" layer="-1.00" shape="952.784673,379.121830 954.344514,351.581316 969.291876,352.429286 967.731963,379.969798 952.784673,379.121830">
        <param key="building" value="yes"/>
        <param key="building:levels" value="5"/>
    </poly>
    <poly id="375" type="building" color="255,230,230" fill="1" height="31.70" layer="-1.00" shape="88.810679,119.244266 93.638564,138.965700 81.925676,141.811012 77.097756,122.089589 88.810679,119.244266">
        <param key="building" value="yes"/>
        <param key="height" value="31.7"/>
    </poly>
    <poly id="3750" type="building" color="255,230,230" fill="1" height="37.40" layer="-1.00" shape="983.495614,334.660358 988.979272,321.749378 1004.839404,328.447172 999.363153,341.358389 983.495614,334.660358">
        <param key="building" value="yes"/>
        <param key="height" value="37.4"/>
    </poly>
    <poly id="3755" type="building" color="255,230,230" fill="1" height="25.20" layer="-1.00" shape="989.766828,318.927575 998.583828,298.140179 1014.847905,305.007362 1006.023788,325.783370 989.766828,318.927575">
        <param key="building" value="yes"/>
        <param key="height" value="25.2"/>
    </poly>
    <poly id="3760" type="building" color="255,230,230" fill="1" height="12.30" layer="-1.00" shape="1000.143670,296.490374 1009.065669,275.461748 1019.352927,279.802367 1010.430895,300.830978 1000.143670,296.490374">
        <param key="building" value="yes"/>
        <param key="height" value="12.3"/>
    </poly>
    <poly id="3765" type="building" color="255,230,230" fill="1" layer="-1.00" shape="960.503737,325.675379 967.111459,310.120793 977.435500,314.473703 970.827379,330.039391 960.503737,325.675379">
        <param key="building" value="yes"/>
        <param key="building:levels" value="5"/>
    </poly>
    <poly id="3770" type="building" color="255,230,230" fill="1" height="12.80" layer="-1.00" shape="963.558634,304.827532 970.012706,289.634942 985.542699,296.188050 979.096030,311.380874 963.558634,304.827532">
        <param key="building" value="yes"/>
        <param key="height" value="12.8"/>
    </poly>
    <poly id="3775" type="building" color="255,230,230" fill="1" height="21.00" layer="-1.00" shape="1008.453676,429.027478 1022.981480,451.179320 1010.174830,459.526761 995.647002,437.374953 1008.453676,429.027478">
        <param key="building" value="yes"/>
        <param key="height" value="21.0"/>
    </poly>
    <poly id="3780" type="building" color="255,230,230" fill="1" height="34.20" layer="-1.00" shape="1002.792429,469.336343 1023.693714,486.206398 1017.299904,494.079902 996.406071,477.210120 1002.792429,469.336343">
        <param key="building" value="yes"/>
        <param key="height" value="34.2"/>
    </poly>
    <poly id="3785" type="building" color="255,230,230" fill="1" height="10.50" layer="-1.00" shape="1024.809023,488.469192 1034.683417,496.434240 1026.463381,506.571627 1016.589370,498.595480 1024.809023,488.469192">
        <param key="building" value="yes"/>
        <param key="height" value="10.5"/>
    </poly>
    <poly id="3790" type="building" color="255,230,230" fill="1" height="12.80" layer="-1.00" shape="918.283590,540.659419 931.312823,547.595573 925.734347,558.022256 912.705132,551.086115 918.283590,540.659419">
        <param key="building" value="yes"/>
        <param key="height" value="12.8"/>
    </poly>
    <poly id="3795" type="building" color="255,230,230" fill="1" height="34.00" layer="-1.00" shape="934.647970,548.731420 947.772368,555.715320 941.438981,567.551866 928.322043,560.568229 934.647970,548.731420">
        <param key="building" value="yes"/>
        <param key="height" value="34.0"/>
    </poly>
    <poly id="380" type="building" color="255,230,230" fill="1" height="8.50" layer="-1.00" shape="85.573690,48.473931 101.123098,43.598679 104.597076,54.607523 89.047694,59.482765 85.573690,48.473931">
        <param key="building" value="yes"/>
        <param key="height" value="8.5"/>
    </poly>
    <poly id="3800" type="building" color="255,230,230" fill="1" height="24.90" layer="-1.00" shape="932.540940,519.509832 956.485303,532.254086 951.542602,541.489389 927.598270,528.745154 932.540940,519.509832">
        <param key="building" value="yes"/>
        <param key="height" value="24.9"/>
    </poly>
    <poly id="3805" type="building" color="255,230,230" fill="1" layer="-1.00" shape="967.714772,539.341149 980.250799,553.848899 970.113240,562.553287 957.577210,548.045560 967.714772,539.341149">
        <param key="building" value="yes"/>
        <param key="building:levels" value="12"/>
    </poly>
    <poly id="3810" type="building" color="255,230,230" fill="1" layer="-1.00" shape="984.232250,553.482238 995.599909,566.637803 983.583478,576.958978 972.215816,563.803437 984.232250,553.482238">
        <param key="building" value="yes"/>
        <param key="building:levels" value="5"/>
    </poly>
    <poly id="3815" type="building" color="255,230,230" fill="1" height="12.50" layer="-1.00" shape="1006.016812,583.922594 1020.370221,563.466270 1032.368043,571.836600 1018.014608,592.292895 1006.016812,583.922594">
        <param key="building" value="yes"/>
        <param key="height" value="12.5"/>
    </poly>
    <poly id="3820" type="building" color="255,230,230" fill="1" height="8.50" layer="-1.00" shape="1023.018093,560.684852 1038.005552,539.315310 1049.254098,547.159765 1034.266613,568.529278 1023.018093,560.684852">
        <param key="building" value="yes"/>
        <param key="height" value="8.5"/>
    </poly>
    <poly id="3825" type="building" color="255,230,230" fill="1" height="30.10" layer="-1.00" shape="993.547451,550.847359 1003.599162,536.510250 1015.997194,545.161043 1005.938026,559.497881 993.547451,550.847359">
        <param key="building" value="yes"/>
        <param key="height" value="30.1"/>
    </poly>
    <poly id="3830" type="building" color="255,230,230" fill="1" height="32.00" layer="-1.00" shape="1001.780100,532.810737 1011.902172,518.375873 1026.606926,528.628638 1016.477392,543.063227 1001.780100,532.810737">
        <param key="building" value="yes"/>
        <param key="height" value="32.0"/>
    </poly>
    <poly id="3835" type="building" color="255,230,230" fill="1" layer="-1.00" shape="1015.187716,606.806455 1037.840954,612.542597 1034.424383,625.990430 1011.771197,620.254300 1015.187716,606.806455">
        <param key="building" value="yes"/>
        <param key="building:levels" value="12"/>
    </poly>
    <poly id="3840" type="building" color="255,230,230" fill="1" height="16.90" layer="-1.00" shape="1047.590185,614.929227 1062.024509,616.839451 1060.019689,631.925865 1045.585404,630.015645 1047.590185,614.929227">
        <param key="building" value="yes"/>
        <param key="height" value="16.9"/>
    </poly>
    <poly id="3845" type="building" color="255,230,230" fill="1" layer="-1.00" shape="1050.717472,587.074319 1077.621476,590.639498 1075.615490,605.759248 1048.711557,602.194076 1050.717472,587.074319">
        <param key="building" value="yes"/>
        <param key="building:levels" value="10"/>
    </poly>
    <poly id="385" type="building" color="255,230,230" fill="1" height="12.00" layer="-1.00" shape="102.187626,43.167046 117.413466,38.392258 120.948038,49.592287 105.722223,54.367065 102.187626,43.167046">
        <param key="building" value="yes"/>
        <param key="height" value="12.0"/>
    </poly>
    <poly id="3850" type="building" color="255,230,230" fill="1" layer="-1.00" shape="921.920303,725.354578 925.283826,737.150298 913.082076,740.600483 909.726343,728.793907 921.920303,725.354578">
        <param key="building" value="yes"/>
        <param key="building:levels" value="8"/>
    </poly>
    <poly id="3855" type="building" color="255,230,230" fill="1" height="14.60" layer="-1.00" shape="927.276969,740.544112 931.552138,755.563742 919.402862,759.004551 915.128039,743.973818 927.276969,740.544112">
        <param key="building" value="yes"/>
        <param key="height" value="14.6"/>
    </poly>
    <poly id="3860" type="building" color="255,230,230" fill="1" layer="-1.00" shape="929.816534,757.129760 933.698094,770.789874 919.624520,774.766735 915.735492,761.106381 929.816534,757.129760">
        <param key="building" value="yes"/>
        <param key="building:levels" value="9"/>
    </poly>
    <poly id="3865" type="building" color="255,230,230" fill="1" height="12.50" layer="-1.00" shape="935.540309,771.808728 939.928405,787.232713 928.681472,790.414586 924.285911,774.990361 935.540309,771.808728">
        <param key="building" value="yes"/>
        <param key="height" value="12.5"/>
    </poly>
    <poly id="3870" type="building" color="255,230,230" fill="1" layer="-1.00" shape="939.667679,791.218251 943.236631,803.766358 931.651652,807.036983 928.082304,794.499997 939.667679,791.218251">
        <param key="building" value="yes"/>
        <param key="building:levels" value="9"/>
    </poly>
    <poly id="3875" type="building" color="255,230,230" fill="1" layer="-1.00" shape="949.504789,730.143723 955.152050,749.971577 945.438854,752.715492 939.799002,732.887899 949.504789,730.143723">
        <param key="building" value="yes"/>
        <param key="building:levels" value="5"/>
    </poly>
    <poly id="3880" type="building" color="255,230,230" fill="1" height="36.70" layer="-1.00" shape="956.631214,751.378763 964.261896,778.205026 951.668938,781.775472 944.031139,754.937863 956.631214,751.378763">
        <param key="building" value="yes"/>
        <param key="height" value="36.7"/>
    </poly>
    <poly id="3885" type="building" color="255,230,230" fill="1" height="31.10" layer="-1.00" shape="967.262851,724.889043 979.548029,728.696076 974.329099,745.476761 962.036143,741.680602 967.262851,724.889043">
        <param key="building" value="yes"/>
        <param key="height" value="31.1"/>
    </poly>
    <poly id="3890" type="building" color="255,230,230" fill="1" height="38.30" layer="-1.00" shape="982.277912,730.111991 997.503922,734.819150 993.779852,746.787986 978.553872,742.080836 982.277912,730.111991">
        <param key="building" value="yes"/>
        <param key="height" value="38.3"/>
    </poly>
    <poly id="3895" type="building" color="255,230,230" fill="1" layer="-1.00" shape="955.160021,687.787397 977.726074,694.777647 972.515314,711.536357 949.941511,704.556989 955.160021,687.787397">
        <param key="building" value="yes"/>
        <param key="building:levels" value="8"/>
    </poly>
    <poly id="390" type="building" color="255,230,230" fill="1" layer="-1.00" shape="120.745733,38.737553 137.416267,33.521671 142.653728,50.130436 125.990302,55.357664 120.745733,38.737553">
        <param key="building" value="yes"/>
        <param key="building:levels" value="6"/>
    </poly>
    <poly id="3900" type="building" color="255,230,230" fill="1" layer="-1.00" shape="978.579368,699.735287 995.507952,704.967049 991.649899,717.376425 974.721723,712.133560 978.579368,699.735287">
        <param key="building" value="yes"/>
        <param key="building:levels" value="9"/>
    </poly>
    <poly id="3905" type="building" color="255,230,230" fill="1" height="21.50" layer="-1.00" shape="978.782536,800.323194 987.660078,786.124573 1000.694367,794.218224 991.816428,808.427939 978.782536,800.323194">
        <param key="building" value="yes"/>
        <param key="height" value="21.5"/>
    </poly>
    <poly id="3910" type="building" color="255,230,230" fill="1" layer="-1.00" shape="988.668816,783.588373 996.539338,770.991418 1007.443659,777.767238 999.565682,790.363929 988.668816,783.588373">
        <param key="building" value="yes"/>
        <param key="building:levels" value="9"/>
    </poly>
    <poly id="3915" type="building" color="255,230,230" fill="1" layer="-1.00" shape="984.968023,833.576312 1008.111380,833.354106 1008.254223,847.689500 985.103485,847.911453 984.968023,833.576312">
        <param key="building" value="yes"/>
        <param key="building:levels" value="6"/>
    </poly>
    <poly id="3920" type="building" color="255,230,230" fill="1" layer="-1.00" shape="958.780333,852.566215 965.041533,873.616390 953.797322,876.942939 947.536086,855.892776 958.780333,852.566215">
        <param key="building" value="yes"/>
        <param key="building:levels" value="4"/>
    </poly>
    <poly id="3925" type="building" color="255,230,230" fill="1" layer="-1.00" shape="991.598491,856.263381 996.180487,871.671699 979.055100,876.725039 974.480128,861.328100 991.598491,856.263381">
        <param key="building" value="yes"/>
        <param key="building:levels" value="9"/>
    </poly>
    <poly id="3930" type="building" color="255,230,230" fill="1" height="36.30" layer="-1.00" shape="970.636805,888.124191 985.639259,911.182095 974.685545,918.267918 959.690507,895.210292 970.636805,888.124191">
        <param key="building" value="yes"/>
        <param key="height" value="36.3"/>
    </poly>
    <poly id="3935" type="building" color="255,230,230" fill="1" layer="-1.00" shape="986.575241,915.230174 996.897639,931.098784 982.678299,940.299891 972.355882,924.431307 986.575241,915.230174">
        <param key="building" value="yes"/>
        <param key="building:levels" value="9"/>
    </poly>
    <poly id="3940" type="building" color="255,230,230" fill="1" height="11.50" layer="-1.00" shape="977.532235,1003.802058 980.019800,990.957124 990.288375,992.938383 987.800787,1005.783314 977.532235,1003.802058">
        <param key="building" value="yes"/>
        <param key="height" value="11.5"/>
    </poly>
    <poly id="3945" type="building" color="255,230,230" fill="1" height="11.50" layer="-1.00" shape="974.320549,987.505275 979.233888,962.102606 994.918153,965.122910 990.004745,990.525568 974.320549,987.505275">
        <param key="building" value="yes"/>
        <param key="height" value="11.5"/>
    </poly>
    <poly id="395" type="building" color="255,230,230" fill="1" layer="-1.00" shape="140.361792,31.851319 155.519631,27.107728 159.330086,39.184866 144.172274,43.928446 140.361792,31.851319">
        <param key="building" value="yes"/>
        <param key="building:levels" value="13"/>
    </poly>
    <poly id="3950" type="building" color="255,230,230" fill="1" height="26.20" layer="-1.00" shape="1018.330469,1031.199937 1032.575970,1032.936899 1031.260177,1043.707292 1017.021766,1041.981696 1018.330469,1031.199937">
        <param key="building" value="yes"/>
        <param key="height" value="26.2"/>
    </poly>
    <poly id="3955" type="building" color="255,230,230" fill="1" height="22.10" layer="-1.00" shape="1050.076232,97.643512 1047.656036,117.767242 1035.172703,116.267727 1037.600294,96.144243 1050.076232,97.643512">
        <param key="building" value="yes"/>
        <param key="height" value="22.1"/>
    </poly>
    <poly id="3960" type="building" color="255,230,230" fill="1" layer="-1.00" shape="1081.496356,85.706023 1079.500796,102.283654 1064.762744,100.507881 1066.758261,83.930246 1081.496356,85.706023">
        <param key="building" value="yes"/>
        <param key="building:levels" value="5"/>
    </poly>
    <poly id="3965" type="building" color="255,230,230" fill="1" height="38.10" layer="-1.00" shape="1073.090259,104.226282 1071.468428,117.667778 1060.750685,116.372299 1062.372117,102.941913 1073.090259,104.226282">
        <param key="building" value="yes"/>
        <param key="height" value="38.1"/>
    </poly>
    <poly id="3970" type="building" color="255,230,230" fill="1" layer="-1.00" shape="1047.720980,127.783026 1055.047689,149.280786 1042.700911,153.460219 1035.381976,131.951613 1047.720980,127.783026">
        <param key="building" value="yes"/>
        <param key="building:levels" value="4"/>
    </poly>
    <poly id="3975" type="building" color="255,230,230" fill="1" height="30.00" layer="-1.00" shape="1074.019597,119.533877 1078.533415,132.781434 1065.990553,137.032101 1061.477085,123.773441 1074.019597,119.533877">
        <param key="building" value="yes"/>
        <param key="height" value="30.0"/>
    </poly>
    <poly id="3980" type="building" color="255,230,230" fill="1" height="35.90" layer="-1.00" shape="1080.057502,135.291651 1084.347515,147.886357 1071.571456,152.207041 1067.281420,139.612345 1080.057502,135.291651">
        <param key="building" value="yes"/>
        <param key="height" value="35.9"/>
    </poly>
    <poly id="3985" type="building" color="255,230,230" fill="1" layer="-1.00" shape="1084.628417,149.275468 1092.035987,171.020786 1078.054794,175.745918 1070.647180,154.000619 1084.628417,149.275468">
        <param key="building" value="yes"/>
        <param key="building:levels" value="4"/>
    </poly>
    <poly id="3990" type="building" color="255,230,230" fill="1" height="38.00" layer="-1.00" shape="1096.228402,214.153710 1085.058274,224.970524 1072.964993,212.558094 1084.135119,201.741257 1096.228402,214.153710">
        <param key="building" value="yes"/>
        <param key="height" value="38.0"/>
    </poly>
    <poly id="3995" type="building" color="255,230,230" fill="1" layer="-1.00" shape="1079.246278,223.517542 1068.214962,234.194420 1059.274684,225.014658 1070.305999,214.337764 1079.246278,223.517542">
        <param key="building" value="yes"/>
        <param key="building:levels" value="12"/>
    </poly>
    <poly id="400" type="building" color="255,230,230" fill="1" height="20.60" layer="-1.00" shape="64.949986,21.191713 89.101965,13.622779 94.360043,30.287810 70.208124,37.856721 64.949986,21.191713">
        <param key="building" value="yes"/>
        <param key="height" value="20.6"/>
    </poly>
    <poly id="4000" type="building" color="255,230,230" fill="1" height="10.00" layer="-1.00" shape="1066.003507,233.741663 1054.133351,245.224786 1046.632546,237.528795 1058.510513,226.034793 1066.003507,233.741663">
        <param key="building" value="yes"/>
        <param key="height" value="10.0"/>
    </poly>
    <poly id="4005" type="building" color="255,230,230" fill="1" height="29.20" layer="-1.00" shape="1053.070241,247.603381 1035.487936,264.624217 1026.857423,255.755343 1044.439726,238.734481 1053.070241,247.603381">
        <param key="building" value="yes"/>
        <param key="height" value="29.2"/>
    </poly>
    <poly id="4010" type="building" color="255,230,230" fill="1" height="35.10" layer="-1.00" shape="1099.608044,390.206586 1085.506505,407.144216 1071.827514,395.835487 1085.929409,378.886710 1099.608044,390.206586">
        <param key="building" value="yes"/>
        <param key="height" value="35.1"/>
    </poly>
    <poly id="4015" type="building" color="255,230,230" fill="1" height="8.80" layer="-1.00" shape="1082.587945,409.115406 1071.544131,422.384250 1061.415334,414.010034 1072.459138,400.741171 1082.587945,409.115406">
        <param key="building" value="yes"/>
        <param key="height" value="8.8"/>
    </poly>
    <poly id="4020" type="building" color="255,230,230" fill="1" height="34.70" layer="-1.00" shape="1120.992385,404.233821 1106.479352,421.669347 1098.256393,414.861296 1112.769415,397.425749 1120.992385,404.233821">
        <param key="building" value="yes"/>
        <param key="height" value="34.7"/>
    </poly>
    <poly id="4025" type="building" color="255,230,230" fill="1" height="20.20" layer="-1.00" shape="1105.801588,425.651963 1096.100370,437.308174 1085.660763,428.656413 1095.354159,417.011049 1105.801588,425.651963">
        <param key="building" value="yes"/>
        <param key="height" value="20.2"/>
    </poly>
    <poly id="4030" type="building" color="255,230,230" fill="1" layer="-1.00" shape="1066.979631,430.552960 1060.837754,451.508223 1050.727593,448.553123 1056.869061,427.608964 1066.979631,430.552960">
        <param key="building" value="yes"/>
        <param key="building:levels" value="4"/>
    </poly>
    <poly id="4035" type="building" color="255,230,230" fill="1" height="20.70" layer="-1.00" shape="1061.757177,453.174739 1057.441659,467.882934 1040.893540,463.053259 1045.209016,448.345053 1061.757177,453.174739">
        <param key="building" value="yes"/>
        <param key="height" value="20.7"/>
    </poly>
    <poly id="4040" type="building" color="255,230,230" fill="1" height="36.90" layer="-1.00" shape="1096.896509,439.760506 1091.713300,457.454666 1075.681372,452.775791 1080.871598,435.092981 1096.896509,439.760506">
        <param key="building" value="yes"/>
        <param key="height" value="36.9"/>
    </poly>
    <poly id="4045" type="building" color="255,230,230" fill="1" height="39.80" layer="-1.00" shape="1091.845030,460.618952 1086.864325,477.607857 1070.817575,472.928492 1075.798234,455.939575 1091.845030,460.618952">
        <param key="building" value="yes"/>
        <param key="height" value="39.8"/>
    </poly>
    <poly id="405" type="building" color="255,230,230" fill="1" height="35.60" layer="-1.00" shape="92.992099,16.211965 113.042237,9.929861 117.694790,24.660940 97.637256,30.942778 92.992099,16.211965">
        <param key="building" value="yes"/>
        <param key="height" value="35.6"/>
    </poly>
    <poly id="4050" type="building" color="255,230,230" fill="1" layer="-1.00" shape="1067.759923,551.120803 1075.049996,568.155791 1060.030643,574.548262 1052.733098,557.513043 1067.759923,551.120803">
        <param key="building" value="yes"/>
        <param key="building:levels" value="7"/>
    </poly>
    <poly id="4055" type="building" color="255,230,230" fill="1" height="36.40" layer="-1.00" shape="1081.827313,518.160226 1086.963572,530.160392 1076.235326,534.728006 1071.099050,522.727850 1081.827313,518.160226">
        <param key="building" value="yes"/>
        <param key="height" value="36.4"/>
    </poly>
    <poly id="4060" type="building" color="255,230,230" fill="1" height="30.80" layer="-1.00" shape="1089.753268,532.234816 1095.842244,546.458948 1082.590698,552.098690 1076.501697,537.874573 1089.753268,532.234816">
        <param key="building" value="yes"/>
        <param key="height" value="30.8"/>
    </poly>
    <poly id="4065" type="building" color="255,230,230" fill="1" layer="-1.00" shape="1098.063537,547.279221 1108.764133,572.273125 1093.744748,578.665507 1083.044102,553.671633 1098.063537,547.279221">
        <param key="building" value="yes"/>
        <param key="building:levels" value="13"/>
    </poly>
    <poly id="4070" type="building" color="255,230,230" fill="1" height="39.60" layer="-1.00" shape="1112.840721,573.945859 1118.522550,587.210578 1101.991955,594.252985 1096.310472,580.977170 1112.840721,573.945859">
        <param key="building" value="yes"/>
        <param key="height" value="39.6"/>
    </poly>
    <poly id="4075" type="building" color="255,230,230" fill="1" height="39.80" layer="-1.00" shape="1102.444867,645.804966 1086.457174,659.285531 1075.720570,646.640567 1091.701204,633.148607 1102.444867,645.804966">
        <param key="building" value="yes"/>
        <param key="height" value="39.8"/>
    </poly>
    <poly id="4080" type="building" color="255,230,230" fill="1" layer="-1.00" shape="1085.378917,659.683138 1065.658138,676.331392 1056.547489,665.599302 1076.267900,648.962131 1085.378917,659.683138">
        <param key="building" value="yes"/>
        <param key="building:levels" value="7"/>
    </poly>
    <poly id="4085" type="building" color="255,230,230" fill="1" layer="-1.00" shape="1038.073146,662.262406 1032.019838,675.287669 1018.249685,668.916005 1024.302592,655.901842 1038.073146,662.262406">
        <param key="building" value="yes"/>
        <param key="building:levels" value="4"/>
    </poly>
    <poly id="4090" type="building" color="255,230,230" fill="1" height="14.80" layer="-1.00" shape="1031.732376,676.969177 1025.928387,689.446528 1013.954790,683.903072 1019.758756,671.425709 1031.732376,676.969177">
        <param key="building" value="yes"/>
        <param key="height" value="14.8"/>
    </poly>
    <poly id="4095" type="building" color="255,230,230" fill="1" height="15.20" layer="-1.00" shape="1023.669130,692.630444 1016.074762,708.963955 1005.735951,704.187633 1013.330293,687.854110 1023.669130,692.630444">
        <param key="building" value="yes"/>
        <param key="height" value="15.2"/>
    </poly>
    <poly id="410" type="building" color="255,230,230" fill="1" layer="-1.00" shape="114.588428,10.015042 126.239141,6.366617 130.790507,20.782787 119.139818,24.431202 114.588428,10.015042">
        <param key="building" value="yes"/>
        <param key="building:levels" value="13"/>
    </poly>
    <poly id="4100" type="building" color="255,230,230" fill="1" layer="-1.00" shape="1058.597793,674.591585 1049.774704,693.576228 1040.249920,689.172169 1049.072982,670.187513 1058.597793,674.591585">
        <param key="building" value="yes"/>
        <param key="building:levels" value="12"/>
    </poly>
    <poly id="4105" type="building" color="255,230,230" fill="1" layer="-1.00" shape="1053.745164,697.292578 1045.677061,714.644841 1031.980278,708.308986 1040.048345,690.956705 1053.745164,697.292578">
        <param key="building" value="yes"/>
        <param key="building:levels" value="4"/>
    </poly>
    <poly id="4110" type="building" color="255,230,230" fill="1" height="19.70" layer="-1.00" shape="1037.384043,770.964727 1050.800569,793.357449 1039.850765,799.875857 1026.433842,777.494276 1037.384043,770.964727">
        <param key="building" value="yes"/>
        <param key="height" value="19.7"/>
    </poly>
    <poly id="4115" type="building" color="255,230,230" fill="1" height="17.50" layer="-1.00" shape="1027.643670,847.051706 1023.249476,860.566759 1011.493453,856.755176 1015.887246,843.251229 1027.643670,847.051706">
        <param key="building" value="yes"/>
        <param key="height" value="17.5"/>
    </poly>
    <poly id="4120" type="building" color="255,230,230" fill="1" layer="-1.00" shape="1023.874313,863.903415 1017.304646,884.087717 1007.573880,880.945148 1014.143515,860.760836 1023.874313,863.903415">
        <param key="building" value="yes"/>
        <param key="building:levels" value="13"/>
    </poly>
    <poly id="4125" type="building" color="255,230,230" fill="1" height="22.90" layer="-1.00" shape="1016.760937,885.860733 1012.641053,898.528308 1000.295688,894.530008 1004.415546,881.862424 1016.760937,885.860733">
        <param key="building" value="yes"/>
        <param key="height" value="22.9"/>
    </poly>
    <poly id="4130" type="building" color="255,230,230" fill="1" layer="-1.00" shape="1058.168918,846.310563 1053.990867,859.154175 1039.575219,854.496384 1043.753613,841.641648 1058.168918,846.310563">
        <param key="building" value="yes"/>
        <param key="building:levels" value="4"/>
    </poly>
    <poly id="4135" type="building" color="255,230,230" fill="1" height="16.80" layer="-1.00" shape="1051.067300,859.511895 1046.424096,873.786258 1035.566554,870.271910 1040.209732,855.997539 1051.067300,859.511895">
        <param key="building" value="yes"/>
        <param key="height" value="16.8"/>
    </poly>
    <poly id="4140" type="building" color="255,230,230" fill="1" height="34.50" layer="-1.00" shape="1049.600113,877.208831 1043.486602,896.006564 1028.430309,891.138075 1034.543774,872.340328 1049.600113,877.208831">
        <param key="building" value="yes"/>
        <param key="height" value="34.5"/>
    </poly>
    <poly id="4145" type="building" color="255,230,230" fill="1" height="24.10" layer="-1.00" shape="1044.283525,897.991618 1039.233242,913.520667 1024.324254,908.701652 1029.374498,893.172591 1044.283525,897.991618">
        <param key="building" value="yes"/>
        <param key="height" value="24.1"/>
    </poly>
    <poly id="415" type="building" color="255,230,230" fill="1" layer="-1.00" shape="127.869820,5.041617 154.422937,-3.281057 158.684533,10.224213 132.131469,18.546866 127.869820,5.041617">
        <param key="building" value="yes"/>
        <param key="building:levels" value="11"/>
    </poly>
    <poly id="4150" type="building" color="255,230,230" fill="1" height="10.60" layer="-1.00" shape="1036.478714,914.829815 1031.503263,930.127738 1016.962837,925.421286 1021.938252,910.123352 1036.478714,914.829815">
        <param key="building" value="yes"/>
        <param key="height" value="10.6"/>
    </poly>
    <poly id="4155" type="building" color="255,230,230" fill="1" layer="-1.00" shape="1037.143293,972.708618 1046.902933,987.812926 1033.157500,996.651572 1023.397843,981.547289 1037.143293,972.708618">
        <param key="building" value="yes"/>
        <param key="building:levels" value="4"/>
    </poly>
    <poly id="420" type="building" color="255,230,230" fill="1" height="12.20" layer="-1.00" shape="58.715355,184.425336 47.044187,202.926537 35.075079,195.416079 46.746220,176.914854 58.715355,184.425336">
        <param key="building" value="yes"/>
        <param key="height" value="12.2"/>
    </poly>
    <poly id="425" type="building" color="255,230,230" fill="1" height="36.30" layer="-1.00" shape="43.608540,205.448352 32.118226,223.666358 19.711384,215.885370 31.201670,197.667340 43.608540,205.448352">
        <param key="building" value="yes"/>
        <param key="height" value="36.3"/>
    </poly>
    <poly id="430" type="building" color="255,230,230" fill="1" layer="-1.00" shape="86.831229,196.560030 76.473361,212.980086 62.272360,204.070795 72.630200,187.650714 86.831229,196.560030">
        <param key="building" value="yes"/>
        <param key="building:levels" value="9"/>
    </poly>
    <poly id="435" type="building" color="255,230,230" fill="1" height="24.50" layer="-1.00" shape="74.038274,213.643963 59.480381,236.732529 46.526867,228.599384 61.091790,205.522149 74.038274,213.643963">
        <param key="building" value="yes"/>
        <param key="height" value="24.5"/>
    </poly>
    <poly id="440" type="building" color="255,230,230" fill="1" height="19.50" layer="-1.00" shape="101.727280,166.940699 117.027094,164.616151 118.935030,177.018935 103.627809,179.343228 101.727280,166.940699">
        <param key="building" value="yes"/>
        <param key="height" value="19.5"/>
    </poly>
    <poly id="445" type="building" color="255,230,230" fill="1" layer="-1.00" shape="118.053680,163.760459 145.038078,159.657906 146.803915,171.188104 119.827007,175.290896 118.053680,163.760459">
        <param key="building" value="yes"/>
        <param key="building:levels" value="12"/>
    </poly>
    <poly id="450" type="building" color="255,230,230" fill="1" layer="-1.00" shape="102.393112,134.174364 117.685574,131.849566 120.332012,149.105825 105.039221,151.441729 102.393112,134.174364">
        <param key="building" value="yes"/>
        <param key="building:levels" value="7"/>
    </poly>
    <poly id="455" type="building" color="255,230,230" fill="1" layer="-1.00" shape="166.841721,164.371748 190.455494,170.403599 187.397542,182.317311 163.783817,176.285471 166.841721,164.371748">
        <param key="building" value="yes"/>
        <param key="building:levels" value="9"/>
    </poly>
    <poly id="460" type="building" color="255,230,230" fill="1" height="25.40" layer="-1.00" shape="157.471570,128.865819 177.563629,133.989633 173.152317,151.176276 153.060317,146.052475 157.471570,128.865819">
        <param key="building" value="yes"/>
        <param key="height" value="25.4"/>
    </poly>
    <poly id="465" type="building" color="255,230,230" fill="1" height="23.70" layer="-1.00" shape="178.441105,140.249668 200.704099,145.924752 197.749166,157.430246 175.486216,151.755173 178.441105,140.249668">
        <param key="building" value="yes"/>
        <param key="height" value="23.7"/>
    </poly>
    <poly id="470" type="building" color="255,230,230" fill="1" layer="-1.00" shape="41.545137,257.493911 58.567848,279.759992 46.754296,288.732471 29.731571,266.466424 41.545137,257.493911">
        <param key="building" value="yes"/>
        <param key="building:levels" value="12"/>
    </poly>
    <poly id="475" type="building" color="255,230,230" fill="1" layer="-1.00" shape="59.792203,281.225146 74.410715,300.339945 65.401595,307.181111 50.790512,288.066584 59.792203,281.225146">
        <param key="building" value="yes"/>
        <param key="building:levels" value="12"/>
    </poly>
    <poly id="480" type="building" color="255,230,230" fill="1" layer="-1.00" shape="74.473500,302.467135 90.432644,323.351440 81.958385,329.787707 65.999231,308.903425 74.473500,302.467135">
        <param key="building" value="yes"/>
        <param key="building:levels" value="6"/>
    </poly>
    <poly id="485" type="building" color="255,230,230" fill="1" height="22.70" layer="-1.00" shape="92.137501,325.144231 104.137175,340.844674 90.000539,351.586161 78.000853,335.885747 92.137501,325.144231">
        <param key="building" value="yes"/>
        <param key="height" value="22.7"/>
    </poly>
    <poly id="490" type="building" color="255,230,230" fill="1" height="38.50" layer="-1.00" shape="68.822652,247.960179 80.173575,262.804366 69.834701,270.657962 58.484143,255.802682 68.822652,247.960179">
        <param key="building" value="yes"/>
        <param key="height" value="38.5"/>
    </poly>
    <poly id="495" type="building" color="255,230,230" fill="1" layer="-1.00" shape="83.288865,263.398279 98.656387,283.495079 86.017437,293.096266 70.657340,272.999749 83.288865,263.398279">
        <param key="building" value="yes"/>
        <param key="building:levels" value="5"/>
    </poly>
    <poly id="500" type="building" color="255,230,230" fill="1" height="28.90" layer="-1.00" shape="100.027591,286.355926 109.259200,298.436656 97.705585,307.206345 88.481035,295.136997 100.027591,286.355926">
        <param key="building" value="yes"/>
        <param key="height" value="28.9"/>
    </poly>
    <poly id="505" type="building" color="255,230,230" fill="1" height="15.40" layer="-1.00" shape="105.469027,303.538938 113.929996,314.614760 105.738371,320.837941 97.277025,309.773245 105.469027,303.538938">
        <param key="building" value="yes"/>
        <param key="height" value="15.4"/>
    </poly>
    <poly id="510" type="building" color="255,230,230" fill="1" height="33.60" layer="-1.00" shape="117.851257,314.490249 127.132987,326.628324 117.229320,334.162632 107.947584,322.024573 117.851257,314.490249">
        <param key="building" value="yes"/>
        <param key="height" value="33.6"/>
    </poly>
    <poly id="515" type="building" color="255,230,230" fill="1" height="15.30" layer="-1.00" shape="96.945205,369.909891 83.976192,388.923830 70.265502,379.619250 83.234113,360.616394 96.945205,369.909891">
        <param key="building" value="yes"/>
        <param key="height" value="15.3"/>
    </poly>
    <poly id="520" type="building" color="255,230,230" fill="1" height="29.90" layer="-1.00" shape="123.286769,380.961777 113.160851,395.798498 102.013088,388.237506 112.131549,373.400518 123.286769,380.961777">
        <param key="building" value="yes"/>
        <param key="height" value="29.9"/>
    </poly>
    <poly id="525" type="building" color="255,230,230" fill="1" height="38.60" layer="-1.00" shape="66.963176,401.727466 49.602455,415.576480 40.430799,404.154288 57.784462,390.293883 66.963176,401.727466">
        <param key="building" value="yes"/>
        <param key="height" value="38.6"/>
    </poly>
    <poly id="530" type="building" color="255,230,230" fill="1" layer="-1.00" shape="99.669617,415.729498 87.350780,425.563915 76.549518,412.106615 88.868362,402.272175 99.669617,415.729498">
        <param key="building" value="yes"/>
        <param key="building:levels" value="13"/>
    </poly>
    <poly id="535" type="building" color="255,230,230" fill="1" height="16.40" layer="-1.00" shape="83.719762,423.917988 70.108134,434.777235 61.408501,423.938249 75.020135,413.078981 83.719762,423.917988">
        <param key="building" value="yes"/>
        <param key="height" value="16.4"/>
    </poly>
    <poly id="540" type="building" color="255,230,230" fill="1" height="12.40" layer="-1.00" shape="120.826803,311.919685 136.184739,298.960591 147.518715,312.302335 132.153345,325.261150 120.826803,311.919685">
        <param key="building" value="yes"/>
        <param key="height" value="12.4"/>
    </poly>
    <poly id="545" type="building" color="255,230,230" fill="1" height="37.60" layer="-1.00" shape="144.220215,300.954417 150.367349,287.964847 159.912386,292.468156 153.765606,305.446603 144.220215,300.954417">
        <param key="building" value="yes"/>
        <param key="height" value="37.6"/>
    </poly>
    <poly id="550" type="building" color="255,230,230" fill="1" height="27.40" layer="-1.00" shape="147.825305,285.598802 153.227034,274.186415 166.020475,280.200489 160.618352,291.623979 147.825305,285.598802">
        <param key="building" value="yes"/>
        <param key="height" value="27.4"/>
    </poly>
    <poly id="555" type="building" color="255,230,230" fill="1" height="39.20" layer="-1.00" shape="168.155226,357.153527 181.657421,354.902443 184.444870,371.495916 170.950150,373.747242 168.155226,357.153527">
        <param key="building" value="yes"/>
        <param key="height" value="39.2"/>
    </poly>
    <poly id="560" type="building" color="255,230,230" fill="1" height="28.60" layer="-1.00" shape="182.960365,353.355081 195.414475,351.269168 198.097413,367.202705 185.636270,369.277249 182.960365,353.355081">
        <param key="building" value="yes"/>
        <param key="height" value="28.6"/>
    </poly>
    <poly id="565" type="building" color="255,230,230" fill="1" layer="-1.00" shape="163.529898,328.070591 183.038125,324.819184 185.696204,340.607239 166.187656,343.869749 163.529898,328.070591">
        <param key="building" value="yes"/>
        <param key="building:levels" value="4"/>
    </poly>
    <poly id="570" type="building" color="255,230,230" fill="1" height="38.10" layer="-1.00" shape="51.811432,446.781327 65.076853,454.257399 58.285929,466.246379 45.020157,458.781435 51.811432,446.781327">
        <param key="building" value="yes"/>
        <param key="height" value="38.1"/>
    </poly>
    <poly id="575" type="building" color="255,230,230" fill="1" height="29.30" layer="-1.00" shape="83.418796,465.797720 98.570150,482.104439 86.336932,493.388115 71.193016,477.081677 83.418796,465.797720">
        <param key="building" value="yes"/>
        <param key="height" value="29.3"/>
    </poly>
    <poly id="580" type="building" color="255,230,230" fill="1" height="8.90" layer="-1.00" shape="100.303289,482.162510 114.139139,497.056686 106.623871,503.992336 92.788022,489.098178 100.303289,482.162510">
        <param key="building" value="yes"/>
        <param key="height" value="8.9"/>
    </poly>
    <poly id="585" type="building" color="255,230,230" fill="1" height="30.50" layer="-1.00" shape="111.916748,440.483796 127.606985,457.376081 114.796787,469.207799 99.106549,452.315549 111.916748,440.483796">
        <param key="building" value="yes"/>
        <param key="height" value="30.5"/>
    </poly>
    <poly id="590" type="building" color="255,230,230" fill="1" height="18.00" layer="-1.00" shape="123.694511,462.796906 136.998537,477.117010 129.122067,484.385438 115.818041,470.065352 123.694511,462.796906">
        <param key="building" value="yes"/>
        <param key="height" value="18.0"/>
    </poly>
    <poly id="595" type="building" color="255,230,230" fill="1" height="18.80" layer="-1.00" shape="87.379923,592.946162 80.203861,603.097525 71.087823,596.694999 78.263875,586.543625 87.379923,592.946162">
        <param key="building" value="yes"/>
        <param key="height" value="18.8"/>
    </poly>
    <poly id="600" type="building" color="255,230,230" fill="1" height="32.00" layer="-1.00" shape="79.000299,604.570353 69.103969,618.569234 57.870714,610.682781 67.767400,596.672767 79.000299,604.570353">
        <param key="building" value="yes"/>
        <param key="height" value="32.0"/>
    </poly>
    <poly id="605" type="building" color="255,230,230" fill="1" height="19.40" layer="-1.00" shape="68.494376,619.427774 60.059772,631.361678 51.191447,625.123246 59.625668,613.200443 68.494376,619.427774">
        <param key="building" value="yes"/>
        <param key="height" value="19.4"/>
    </poly>
    <poly id="610" type="building" color="255,230,230" fill="1" height="39.80" layer="-1.00" shape="57.720755,633.608678 42.633555,654.966084 29.952910,646.052101 45.047147,624.706025 57.720755,633.608678">
        <param key="building" value="yes"/>
        <param key="height" value="39.8"/>
    </poly>
    <poly id="615" type="building" color="255,230,230" fill="1" layer="-1.00" shape="40.669842,656.235437 30.914645,670.027706 22.482593,664.104335 32.230711,650.300689 40.669842,656.235437">
        <param key="building" value="yes"/>
        <param key="building:levels" value="11"/>
    </poly>
    <poly id="620" type="building" color="255,230,230" fill="1" height="30.00" layer="-1.00" shape="115.922832,605.384719 108.355828,616.090381 95.340475,606.942515 102.900026,596.236588 115.922832,605.384719">
        <param key="building" value="yes"/>
        <param key="height" value="30.0"/>
    </poly>
    <poly id="625" type="building" color="255,230,230" fill="1" layer="-1.00" shape="103.642562,617.189698 90.736521,635.449133 79.110603,627.282451 92.016622,609.022990 103.642562,617.189698">
        <param key="building" value="yes"/>
        <param key="building:levels" value="8"/>
    </poly>
    <poly id="630" type="building" color="255,230,230" fill="1" layer="-1.00" shape="91.235902,637.657711 79.721699,653.938849 67.193954,645.130038 78.700697,628.848626 91.235902,637.657711">
        <param key="building" value="yes"/>
        <param key="building:levels" value="11"/>
    </poly>
    <poly id="635" type="building" color="255,230,230" fill="1" height="20.50" layer="-1.00" shape="76.647920,653.001406 67.744713,665.587164 57.646587,658.495310 66.549780,645.909537 76.647920,653.001406">
        <param key="building" value="yes"/>
        <param key="height" value="20.5"/>
    </poly>
    <poly id="640" type="building" color="255,230,230" fill="1" height="35.70" layer="-1.00" shape="65.167762,665.823488 53.911056,681.757262 45.697347,675.985808 56.954039,660.052018 65.167762,665.823488">
        <param key="building" value="yes"/>
        <param key="height" value="35.7"/>
    </poly>
    <poly id="645" type="building" color="255,230,230" fill="1" height="37.00" layer="-1.00" shape="118.276764,554.250071 123.340273,532.256521 134.410223,534.797086 129.346672,556.790627 118.276764,554.250071">
        <param key="building" value="yes"/>
        <param key="height" value="37.0"/>
    </poly>
    <poly id="650" type="building" color="255,230,230" fill="1" layer="-1.00" shape="124.512317,529.280618 128.024656,514.022023 141.467071,517.098276 137.954324,532.367977 124.512317,529.280618">
        <param key="building" value="yes"/>
        <param key="building:levels" value="4"/>
    </poly>
    <poly id="655" type="building" color="255,230,230" fill="1" height="27.20" layer="-1.00" shape="95.997011,550.900008 101.443205,527.261475 111.301483,529.516621 105.862687,553.155395 95.997011,550.900008">
        <param key="building" value="yes"/>
        <param key="height" value="27.2"/>
    </poly>
    <poly id="660" type="building" color="255,230,230" fill="1" layer="-1.00" shape="98.923647,523.116021 101.904353,510.164959 114.578043,513.070751 111.597309,526.021806 98.923647,523.116021">
        <param key="building" value="yes"/>
        <param key="building:levels" value="8"/>
    </poly>
    <poly id="665" type="building" color="255,230,230" fill="1" layer="-1.00" shape="112.109764,585.841866 125.067342,582.493198 128.510992,595.726298 115.553441,599.074957 112.109764,585.841866">
        <param key="building" value="yes"/>
        <param key="building:levels" value="9"/>
    </poly>
    <poly id="670" type="building" color="255,230,230" fill="1" height="31.70" layer="-1.00" shape="128.237201,581.453435 151.102690,575.544075 154.216094,587.519999 131.350648,593.429346 128.237201,581.453435">
        <param key="building" value="yes"/>
        <param key="height" value="31.7"/>
    </poly>
    <poly id="675" type="building" color="255,230,230" fill="1" layer="-1.00" shape="153.096478,576.267341 176.720733,570.160989 180.091396,583.124653 156.467189,589.230989 153.096478,576.267341">
        <param key="building" value="yes"/>
        <param key="building:levels" value="12"/>
    </poly>
    <poly id="680" type="building" color="255,230,230" fill="1" height="25.60" layer="-1.00" shape="178.226005,567.685816 197.425970,562.721874 201.878610,579.838493 182.678696,584.802419 178.226005,567.685816">
        <param key="building" value="yes"/>
        <param key="height" value="25.6"/>
    </poly>
    <poly id="685" type="building" color="255,230,230" fill="1" layer="-1.00" shape="148.993378,542.718074 167.682746,537.881556 170.704301,549.487248 152.007529,554.323506 148.993378,542.718074">
        <param key="building" value="yes"/>
        <param key="building:levels" value="12"/>
    </poly>
    <poly id="690" type="building" color="255,230,230" fill="1" layer="-1.00" shape="23.291040,726.448762 30.909019,739.999638 18.835388,746.760440 11.209953,733.209332 23.291040,726.448762">
        <param key="building" value="yes"/>
        <param key="building:levels" value="11"/>
    </poly>
    <poly id="695" type="building" color="255,230,230" fill="1" height="18.10" layer="-1.00" shape="32.242615,741.312686 38.223173,751.949315 23.182852,760.357529 17.194840,749.720667 32.242615,741.312686">
        <param key="building" value="yes"/>
        <param key="height" value="18.1"/>
    </poly>
    <poly id="700" type="building" color="255,230,230" fill="1" layer="-1.00" shape="37.355804,754.724041 47.932724,773.525455 36.633447,779.844862 26.056504,761.043468 37.355804,754.724041">
        <param key="building" value="yes"/>
        <param key="building:levels" value="4"/>
    </poly>
    <poly id="705" type="building" color="255,230,230" fill="1" height="38.50" layer="-1.00" shape="48.671277,774.596052 58.671716,792.376829 45.778845,799.588547 35.778382,781.807793 48.671277,774.596052">
        <param key="building" value="yes"/>
        <param key="height" value="38.5"/>
    </poly>
    <poly id="710" type="building" color="255,230,230" fill="1" height="25.60" layer="-1.00" shape="52.936992,703.498437 62.881409,721.177200 47.165211,729.974381 37.213326,712.295396 52.936992,703.498437">
        <param key="building" value="yes"/>
        <param key="height" value="25.6"/>
    </poly>
    <poly id="715" type="building" color="255,230,230" fill="1" height="39.00" layer="-1.00" shape="60.254532,724.460408 72.609752,746.414506 59.952182,753.489443 47.604371,731.535622 60.254532,724.460408">
        <param key="building" value="yes"/>
        <param key="height" value="39.0"/>
    </poly>
    <poly id="720" type="building" color="255,230,230" fill="1" height="36.10" layer="-1.00" shape="70.149482,703.162742 84.031607,701.992315 85.267954,716.430937 71.385490,717.612474 70.149482,703.162742">
        <param key="building" value="yes"/>
        <param key="height" value="36.1"/>
    </poly>
    <poly id="725" type="building" color="255,230,230" fill="1" height="27.10" layer="-1.00" shape="90.678668,675.623608 103.930349,677.491783 102.123429,690.304157 88.871778,688.435985 90.678668,675.623608">
        <param key="building" value="yes"/>
        <param key="height" value="27.1"/>
    </poly>
    <poly id="730" type="building" color="255,230,230" fill="1" layer="-1.00" shape="106.082641,675.928365 123.492575,678.369846 121.336647,693.596015 103.934198,691.154788 106.082641,675.928365">
        <param key="building" value="yes"/>
        <param key="building:levels" value="8"/>
    </poly>
    <poly id="735" type="building" color="255,230,230" fill="1" height="37.90" layer="-1.00" shape="38.119094,824.410215 25.436416,843.355940 16.025440,837.099365 28.708469,818.142507 38.119094,824.410215">
        <param key="building" value="yes"/>
        <param key="height" value="37.9"/>
    </poly>
    <poly id="740" type="building" color="255,230,230" fill="1" layer="-1.00" shape="24.269291,846.854949 15.075235,860.577016 0.332535,850.770670 9.519502,837.037217 24.269291,846.854949">
        <param key="building" value="yes"/>
        <param key="building:levels" value="7"/>
    </poly>
    <poly id="745" type="building" color="255,230,230" fill="1" layer="-1.00" shape="13.971001,863.087910 0.857065,882.686801 -12.071536,874.076108 1.041999,854.488301 13.971001,863.087910">
        <param key="building" value="yes"/>
        <param key="building:levels" value="13"/>
    </poly>
    <poly id="750" type="building" color="255,230,230" fill="1" height="14.00" layer="-1.00" shape="60.131806,848.367867 50.333672,863.004238 35.453064,853.093042 45.243363,838.467511 60.131806,848.367867">
        <param key="building" value="yes"/>
        <param key="height" value="14.0"/>
    </poly>
    <poly id="755" type="building" color="255,230,230" fill="1" height="14.90" layer="-1.00" shape="88.847819,778.267473 98.261840,767.323283 106.166638,774.085824 96.752611,785.030001 88.847819,778.267473">
        <param key="building" value="yes"/>
        <param key="height" value="14.9"/>
    </poly>
    <poly id="760" type="building" color="255,230,230" fill="1" height="22.60" layer="-1.00" shape="69.527862,763.501103 77.926525,753.746736 86.736166,761.285015 78.344935,771.039618 69.527862,763.501103">
        <param key="building" value="yes"/>
        <param key="height" value="22.6"/>
    </poly>
    <poly id="765" type="building" color="255,230,230" fill="1" height="31.00" layer="-1.00" shape="114.604387,749.167911 131.439751,732.086079 143.414774,743.824947 126.571965,760.906495 114.604387,749.167911">
        <param key="building" value="yes"/>
        <param key="height" value="31.0"/>
    </poly>
    <poly id="770" type="building" color="255,230,230" fill="1" height="25.30" layer="-1.00" shape="91.731175,727.106050 102.808070,715.872672 115.006688,727.830363 103.929416,739.074832 91.731175,727.106050">
        <param key="building" value="yes"/>
        <param key="height" value="25.3"/>
    </poly>
    <poly id="775" type="building" color="255,230,230" fill="1" height="33.00" layer="-1.00" shape="76.693893,845.651691 84.327367,871.842451 74.108722,874.804518 66.482646,848.614021 76.693893,845.651691">
        <param key="building" value="yes"/>
        <param key="height" value="33.0"/>
    </poly>
    <poly id="780" type="building" color="255,230,230" fill="1" layer="-1.00" shape="94.562788,786.825812 98.575318,800.634270 84.078546,804.821485 80.058175,791.023902 94.562788,786.825812">
        <param key="building" value="yes"/>
        <param key="building:levels" value="6"/>
    </poly>
    <poly id="785" type="building" color="255,230,230" fill="1" height="22.80" layer="-1.00" shape="98.024364,804.409816 103.981578,824.847858 91.800689,828.367206 85.843437,807.929178 98.024364,804.409816">
        <param key="building" value="yes"/>
        <param key="height" value="22.8"/>
    </poly>
    <poly id="790" type="building" color="255,230,230" fill="1" height="8.50" layer="-1.00" shape="104.350048,826.517998 109.385808,843.787604 96.219418,847.607699 91.191434,830.327241 104.350048,826.517998">
        <param key="building" value="yes"/>
        <param key="height" value="8.5"/>
    </poly>
    <poly id="795" type="building" color="255,230,230" fill="1" layer="-1.00" shape="106.839695,846.216784 113.784401,870.070277 103.964411,872.912138 97.012231,849.058409 106.839695,846.216784">
        <param key="building" value="yes"/>
        <param key="building:levels" value="9"/>
    </poly>
    <poly id="800" type="building" color="255,230,230" fill="1" layer="-1.00" shape="116.321379,871.690704 121.016084,887.802905 109.316548,891.182575 104.621442,875.081498 116.321379,871.690704">
        <param key="building" value="yes"/>
        <param key="building:levels" value="13"/>
    </poly>
    <poly id="805" type="building" color="255,230,230" fill="1" layer="-1.00" shape="8.958593,922.255586 16.655169,935.008014 7.809986,940.319302 0.113771,927.555773 8.958593,922.255586">
        <param key="building" value="yes"/>
        <param key="building:levels" value="7"/>
    </poly>
    <poly id="810" type="building" color="255,230,230" fill="1" height="22.50" layer="-1.00" shape="28.394126,906.439955 38.390684,922.996708 28.694560,928.813514 18.697986,912.256778 28.394126,906.439955">
        <param key="building" value="yes"/>
        <param key="height" value="22.5"/>
    </poly>
    <poly id="815" type="building" color="255,230,230" fill="1" height="22.10" layer="-1.00" shape="24.717941,949.942314 36.841318,974.358597 23.576258,980.912559 11.452843,956.496304 24.717941,949.942314">
        <param key="building" value="yes"/>
        <param key="height" value="22.1"/>
    </poly>
    <poly id="820" type="building" color="255,230,230" fill="1" layer="-1.00" shape="49.445977,938.843503 60.641498,961.392946 48.883296,967.196257 37.687371,944.657952 49.445977,938.843503">
        <param key="building" value="yes"/>
        <param key="building:levels" value="13"/>
    </poly>
    <poly id="825" type="building" color="255,230,230" fill="1" height="36.50" layer="-1.00" shape="30.733284,897.072240 53.477911,894.507482 54.726658,905.464041 31.974636,908.028544 30.733284,897.072240">
        <param key="building" value="yes"/>
        <param key="height" value="36.5"/>
    </poly>
    <poly id="830" type="building" color="255,230,230" fill="1" layer="-1.00" shape="97.920517,956.166667 101.333585,943.419240 116.817342,947.543005 113.404613,960.279309 97.920517,956.166667">
        <param key="building" value="yes"/>
        <param key="building:levels" value="4"/>
    </poly>
    <poly id="835" type="building" color="255,230,230" fill="1" height="32.10" layer="-1.00" shape="102.807117,941.221143 106.595509,927.051026 123.393177,931.519244 119.604744,945.689350 102.807117,941.221143">
        <param key="building" value="yes"/>
        <param key="height" value="32.1"/>
    </poly>
    <poly id="840" type="building" color="255,230,230" fill="1" layer="-1.00" shape="73.360508,951.138022 78.757139,930.969167 89.606142,933.858326 84.216912,954.027421 73.360508,951.138022">
        <param key="building" value="yes"/>
        <param key="building:levels" value="8"/>
    </poly>
    <poly id="845" type="building" color="255,230,230" fill="1" layer="-1.00" shape="74.909787,926.011518 79.336758,909.448415 93.373984,913.189858 88.946973,929.752951 74.909787,926.011518">
        <param key="building" value="yes"/>
        <param key="building:levels" value="10"/>
    </poly>
    <poly id="850" type="building" color="255,230,230" fill="1" layer="-1.00" shape="74.212803,1002.814044 96.876731,999.979751 98.704572,1014.538347 76.041072,1017.361518 74.212803,1002.814044">
        <param key="building" value="yes"/>
        <param key="building:levels" value="8"/>
    </poly>
    <poly id="855" type="building" color="255,230,230" fill="1" layer="-1.00" shape="98.436499,998.318597 116.875441,996.021493 118.732973,1010.803616 100.294077,1013.100713 98.436499,998.318597">
        <param key="building" value="yes"/>
        <param key="building:levels" value="7"/>
    </poly>
    <poly id="860" type="building" color="255,230,230" fill="1" height="9.60" layer="-1.00" shape="122.475715,995.107698 143.126919,994.787391 143.407803,1012.398346 122.756290,1012.729765 122.475715,995.107698">
        <param key="building" value="yes"/>
        <param key="height" value="9.6"/>
    </poly>
    <poly id="865" type="building" color="255,230,230" fill="1" height="12.00" layer="-1.00" shape="145.080736,996.032251 165.948381,995.697029 166.140282,1007.741939 145.273054,1008.066046 145.080736,996.032251">
        <param key="building" value="yes"/>
        <param key="height" value="12.0"/>
    </poly>
    <poly id="870" type="building" color="255,230,230" fill="1" height="34.60" layer="-1.00" shape="121.524150,965.291159 142.361776,964.965964 142.642300,982.588033 121.804365,982.924339 121.524150,965.291159">
        <param key="building" value="yes"/>
        <param key="height" value="34.6"/>
    </poly>
    <poly id="875" type="building" color="255,230,230" fill="1" height="15.50" layer="-1.00" shape="178.559440,22.950990 192.123403,28.434606 185.849368,43.867640 172.278371,38.372675 178.559440,22.950990">
        <param key="building" value="yes"/>
        <param key="height" value="15.5"/>
    </poly>
    <poly id="880" type="building" color="255,230,230" fill="1" layer="-1.00" shape="194.131517,29.180606 215.718574,37.926128 211.782476,47.596296 190.195452,38.850789 194.131517,29.180606">
        <param key="building" value="yes"/>
        <param key="building:levels" value="12"/>
    </poly>
    <poly id="885" type="building" color="255,230,230" fill="1" height="32.10" layer="-1.00" shape="218.502555,38.853911 234.571829,45.356210 230.165124,56.178833 214.095878,49.676546 218.502555,38.853911">
        <param key="building" value="yes"/>
        <param key="height" value="32.1"/>
    </poly>
    <poly id="890" type="building" color="255,230,230" fill="1" height="15.30" layer="-1.00" shape="237.564505,45.612306 261.657187,55.365479 256.852765,67.164975 232.767567,57.412069 237.564505,45.612306">
        <param key="building" value="yes"/>
        <param key="height" value="15.3"/>
    </poly>
    <poly id="895" type="building" color="255,230,230" fill="1" height="28.10" layer="-1.00" shape="193.354291,-11.400139 208.615503,-5.225412 202.877442,8.879312 187.608824,2.704351 193.354291,-11.400139">
        <param key="building" value="yes"/>
        <param key="height" value="28.1"/>
    </poly>
    <poly id="900" type="building" color="255,230,230" fill="1" height="15.70" layer="-1.00" shape="211.130655,-5.608401 223.357156,-0.659095 217.278311,14.279778 205.044399,9.330235 211.130655,-5.608401">
        <param key="building" value="yes"/>
        <param key="height" value="15.7"/>
    </poly>
    <poly id="905" type="building" color="255,230,230" fill="1" layer="-1.00" shape="224.999875,2.767187 248.240273,12.180189 242.405405,26.504157 219.172126,17.102540 224.999875,2.767187">
        <param key="building" value="yes"/>
        <param key="building:levels" value="4"/>
    </poly>
    <poly id="910" type="building" color="255,230,230" fill="1" layer="-1.00" shape="248.348280,16.066827 268.458718,24.206736 264.417617,34.118128 244.307211,25.978233 248.348280,16.066827">
        <param key="building" value="yes"/>
        <param key="building:levels" value="11"/>
    </poly>
    <poly id="915" type="building" color="255,230,230" fill="1" height="39.10" layer="-1.00" shape="197.904465,188.788859 192.001111,209.163178 181.770764,206.216762 187.674456,185.831320 197.904465,188.788859">
        <param key="building" value="yes"/>
        <param key="height" value="39.1"/>
    </poly>
    <poly id="920" type="building" color="255,230,230" fill="1" height="18.30" layer="-1.00" shape="191.129511,212.060133 184.283173,235.685055 172.998079,232.436272 179.844744,208.800224 191.129511,212.060133">
        <param key="building" value="yes"/>
        <param key="height" value="18.3"/>
    </poly>
    <poly id="925" type="building" color="255,230,230" fill="1" height="36.70" layer="-1.00" shape="220.544168,217.874899 216.670431,231.241024 206.587791,228.332891 210.461506,214.966760 220.544168,217.874899">
        <param key="building" value="yes"/>
        <param key="height" value="36.7"/>
    </poly>
    <poly id="930" type="building" color="255,230,230" fill="1" height="26.60" layer="-1.00" shape="236.548820,170.758271 255.933272,163.664414 260.438919,175.876213 241.054128,182.981167 236.548820,170.758271">
        <param key="building" value="yes"/>
        <param key="height" value="26.6"/>
    </poly>
    <poly id="935" type="building" color="255,230,230" fill="1" height="12.20" layer="-1.00" shape="257.713821,162.533621 273.291053,156.825318 276.779227,166.288236 261.202015,171.996529 257.713821,162.533621">
        <param key="building" value="yes"/>
        <param key="height" value="12.2"/>
    </poly>
    <poly id="940" type="building" color="255,230,230" fill="1" height="38.50" layer="-1.00" shape="276.474932,155.819470 293.861743,149.448704 297.725478,159.925584 280.338693,166.296338 276.474932,155.819470">
        <param key="building" value="yes"/>
        <param key="height" value="38.5"/>
    </poly>
    <poly id="945" type="building" color="255,230,230" fill="1" layer="-1.00" shape="295.968774,149.686259 319.983436,140.878703 326.065310,157.382486 302.051075,166.178900 295.968774,149.686259">
        <param key="building" value="yes"/>
        <param key="building:levels" value="7"/>
    </poly>
    <poly id="950" type="building" color="255,230,230" fill="1" height="36.80" layer="-1.00" shape="235.361055,135.771293 255.492497,128.390940 260.148419,141.008315 240.009574,148.388401 235.361055,135.771293">
        <param key="building" value="yes"/>
        <param key="height" value="36.8"/>
    </poly>
    <poly id="955" type="building" color="255,230,230" fill="1" height="26.80" layer="-1.00" shape="257.447419,128.500992 276.274484,121.599902 280.561468,133.225825 261.734434,140.126900 257.447419,128.500992">
        <param key="building" value="yes"/>
        <param key="height" value="26.8"/>
    </poly>
    <poly id="960" type="building" color="255,230,230" fill="1" height="24.30" layer="-1.00" shape="280.801340,122.519406 299.613206,115.629006 303.176114,125.305844 284.364274,132.196231 280.801340,122.519406">
        <param key="building" value="yes"/>
        <param key="height" value="24.3"/>
    </poly>
    <poly id="965" type="building" color="255,230,230" fill="1" height="14.80" layer="-1.00" shape="234.998605,207.667286 252.416360,226.353483 243.915647,234.235038 226.497892,215.548867 234.998605,207.667286">
        <param key="building" value="yes"/>
        <param key="height" value="14.8"/>
    </poly>
    <poly id="970" type="building" color="255,230,230" fill="1" height="9.50" layer="-1.00" shape="257.982026,185.406806 271.539720,199.947098 262.293909,208.504590 248.743654,193.964569 257.982026,185.406806">
        <param key="building" value="yes"/>
        <param key="height" value="9.5"/>
    </poly>
    <poly id="975" type="building" color="255,230,230" fill="1" height="16.20" layer="-1.00" shape="273.562611,201.138671 291.504660,220.398881 282.734954,228.527262 264.785467,209.266830 273.562611,201.138671">
        <param key="building" value="yes"/>
        <param key="height" value="16.2"/>
    </poly>
    <poly id="980" type="building" color="255,230,230" fill="1" layer="-1.00" shape="191.449629,305.151996 196.035819,320.292615 183.194370,324.156853 178.615590,309.016494 191.449629,305.151996">
        <param key="building" value="yes"/>
        <param key="building:levels" value="12"/>
    </poly>
    <poly id="985" type="building" color="255,230,230" fill="1" height="14.30" layer="-1.00" shape="210.049818,273.676638 214.400604,288.063931 202.717656,291.577554 198.366846,277.190270 210.049818,273.676638">
        <param key="building" value="yes"/>
        <param key="height" value="14.3"/>
    </poly>
    <poly id="990" type="building" color="255,230,230" fill="1" height="37.50" layer="-1.00" shape="220.367007,290.244402 227.662114,314.321139 212.285508,318.945905 204.997784,294.869438 220.367007,290.244402">
        <param key="building" value="yes"/>
        <param key="height" value="37.5"/>
    </poly>
    <poly id="995" type="building" color="255,230,230" fill="1" layer="-1.00" shape="239.019392,266.102995 252.792551,264.662230 254.064533,276.698848 240.291402,278.139608 239.019392,266.102995">
        <param key="building" value="yes"/>
        <param key="building:levels" value="4"/>
    </poly>
</additional>
