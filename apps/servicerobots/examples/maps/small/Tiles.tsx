<?xml version="1.0" encoding="UTF-8"?>
<tileset name="tiles" tilewidth="60" tileheight="60" tilecount="16" columns="4">
 <tile id="0" type="default"/>
 <tile id="2" type="wall"/>
 <tile id="3" type="dooropen"/>
 <tile id="6" type="floor"/>
 <tile id="7" type="doorclosed"/>
</tileset>
