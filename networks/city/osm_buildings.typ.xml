<?xml version="1.0" encoding="UTF-8"?>
<polygonTypes>
    <polygonType id="building" name="building" color="255,230,230" layer="-1" discard="false"/>
</polygonTypes>
