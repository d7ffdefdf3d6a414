<?xml version="1.0" encoding="UTF-8"?>
<tileset name="Rooms" tilewidth="60" tileheight="60" tilecount="16" columns="4">
 <tile id="0" type="floor"/>
 <tile id="1" type="workroom"/>
 <tile id="2" type="bathroom"/>
 <tile id="3" type="utility_room"/>
 <tile id="4" type="kitchen"/>
 <tile id="5" type="reception_room"/>
 <tile id="6" type="conference_room"/>
 <tile id="7" type="server_room"/>
 <tile id="8" type="storeroom"/>
 <tile id="9" type="workshop_room"/>
</tileset>
