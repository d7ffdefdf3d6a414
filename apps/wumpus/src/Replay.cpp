#include "knowteam/wumpus/Replay.hpp"

#include <nlohmann/json.hpp>

#include <fstream>

#include "knowteam/core/Error.hpp"
#include "knowteam/wumpus/WorldFile.hpp"

namespace knowteam::wumpus {

using nlohmann::json;

std::string replayJson(const World& world, const GameResult& result) {
  json doc;
  doc["world"] = json::parse(worldFileText(world));
  json turns = json::array();
  for (const auto& t : result.history) {
    json killed = json::array();
    for (Cell c : t.killed)
      killed.push_back({c.x, c.y});
    turns.push_back({{"turn", t.turn},
                     {"agent", t.agentId},
                     {"action", toString(t.action)},
                     {"perceptions", toString(t.perceptions)},
                     {"x", t.agent.cell.x},
                     {"y", t.agent.cell.y},
                     {"heading", toString(t.agent.heading)},
                     {"alive", t.agent.alive},
                     {"exited", t.agent.exited},
                     {"hasGold", t.agent.hasGold},
                     {"hasArrow", t.agent.hasArrow},
                     {"killed", killed}});
  }
  doc["turns"] = turns;
  json agents = json::array();
  for (const auto& a : result.agents) {
    agents.push_back(
        {{"id", a.id}, {"leftWithGold", a.leftWithGold}, {"died", a.died}, {"actions", a.actions}});
  }
  doc["agents"] = agents;
  doc["informs"] = result.informs;
  return doc.dump() + "\n";
}

void writeReplay(const World& world, const GameResult& result, const std::filesystem::path& path) {
  std::ofstream out(path, std::ios::trunc);
  if (!out)
    throw SystemError("cannot write the replay", Location(path.string()));
  out << replayJson(world, result);
}

const std::string& replayViewerHtml() {
  static const std::string page = R"__html__(<!doctype html>
<html lang="en"><head><meta charset="utf-8"><title>KnowTeam Wumpus World</title>
<style>
 body{font-family:sans-serif;margin:1em;background:#fafafa}
 #grid{display:grid;gap:3px;margin:1em 0}
 .cell{width:84px;height:84px;background:#e8e2d4;border-radius:4px;position:relative;font-size:12px;padding:2px;box-sizing:border-box}
 .trap{background:#333;color:#eee}.gold{outline:3px solid gold}
 .ladder{border:2px dashed #2a7}
 .agent{display:inline-block;width:22px;height:22px;border-radius:50%;color:white;text-align:center;line-height:22px;margin:1px;font-weight:bold}
 .dead{opacity:.35}.wumpus{color:#b00;font-weight:bold}
 #log{font-family:monospace;white-space:pre;max-height:14em;overflow:auto;background:#fff;border:1px solid #ccc;padding:4px}
</style></head><body>
<h2>Wumpus World replay</h2>
<div><button id="first">|&lt;</button><button id="prev">&lt;</button><button id="next">&gt;</button><button id="last">&gt;|</button>
<button id="play">play</button> <input id="slider" type="range" min="0" value="0"> <span id="info"></span></div>
<div id="grid"></div><div id="status"></div><h3>Turns</h3><div id="log"></div>
<script>
const colours=['#1f77b4','#2ca02c','#d62728','#9467bd','#ff7f0e','#8c564b','#e377c2','#17becf'];
const arrow={UP:'↑',RIGHT:'→',DOWN:'↓',LEFT:'←'};
let R=null,at=0,timer=null;
function stateAt(n){
  const w=R.world,agents={},wumpi=new Set();
  for(const t of w.playground){if(t.movableType==='WUMPUS')wumpi.add(t.x+','+t.y);
    if(t.isStartpoint)agents[t.startAgentID]={x:t.x,y:t.y,heading:t.agentHeading,alive:true,exited:false,hasGold:false,perceptions:''};}
  for(let i=0;i<n;i++){const t=R.turns[i];agents[t.agent]={x:t.x,y:t.y,heading:t.heading,alive:t.alive,exited:t.exited,hasGold:t.hasGold,perceptions:t.perceptions};
    for(const k of t.killed)wumpi.delete(k[0]+','+k[1]);}
  return {agents,wumpi};
}
function draw(){
  const w=R.world,n=w.playGroundSize,s=stateAt(at),g=document.getElementById('grid');
  g.style.gridTemplateColumns='repeat('+n+',84px)';g.innerHTML='';
  const tiles={};for(const t of w.playground)tiles[t.x+','+t.y]=t;
  for(let y=n-1;y>=0;y--)for(let x=0;x<n;x++){const t=tiles[x+','+y]||{},d=document.createElement('div');
    d.className='cell'+(t.hasTrap?' trap':'')+(t.hasGold?' gold':'')+(t.isStartpoint?' ladder':'');
    let h='<small>'+x+','+y+'</small> ';if(t.hasTrap)h+='trap ';if(t.hasGold)h+='gold ';
    if(s.wumpi.has(x+','+y))h+='<span class="wumpus">W</span> ';
    const per=[];if(t.hasBreeze)per.push('breeze');if(t.hasStench)per.push('stench');if(per.length)h+='<br><i>'+per.join(' ')+'</i>';
    if(t.isStartpoint)h+='<br>ladder '+t.startAgentID;h+='<br>';
    for(const[id,a]of Object.entries(s.agents))if(a.x===x&&a.y===y&&!a.exited)
      h+='<span class="agent'+(a.alive?'':' dead')+'" title="agent '+id+'" style="background:'+colours[(id-1)%colours.length]+'">'+(a.alive?arrow[a.heading]:'✝')+'</span>';
    d.innerHTML=h;g.appendChild(d);}
  document.getElementById('info').textContent='turn '+at+' of '+R.turns.length;
  document.getElementById('slider').value=at;
  document.getElementById('status').innerHTML=Object.entries(s.agents).map(([id,a])=>'agent '+id+': '+(a.exited?(a.hasGold?'left with gold':'left'):a.alive?'at ('+a.x+','+a.y+') '+a.heading+(a.hasGold?' with gold':'')+', perceives '+(a.perceptions||'—'):'dead')).join('<br>');
  const log=document.getElementById('log');log.textContent=R.turns.slice(0,at).map(t=>'turn '+t.turn+' agent '+t.agent+' '+t.action+' -> ('+t.x+','+t.y+') '+t.heading+' '+t.perceptions+(t.alive?'':' DIED')+(t.exited?' LEFT':'')).join('\n');log.scrollTop=log.scrollHeight;
}
function go(n){at=Math.max(0,Math.min(R.turns.length,n));draw();}
fetch('replay.json').then(r=>r.json()).then(j=>{R=j;document.getElementById('slider').max=R.turns.length;draw();});
document.getElementById('first').onclick=()=>go(0);document.getElementById('prev').onclick=()=>go(at-1);
document.getElementById('next').onclick=()=>go(at+1);document.getElementById('last').onclick=()=>go(R.turns.length);
document.getElementById('slider').oninput=e=>go(+e.target.value);
document.getElementById('play').onclick=()=>{if(timer){clearInterval(timer);timer=null;return;}timer=setInterval(()=>{if(at>=R.turns.length){clearInterval(timer);timer=null;}else go(at+1);},300);};
document.addEventListener('keydown',e=>{if(e.key==='ArrowRight')go(at+1);if(e.key==='ArrowLeft')go(at-1);});
</script></body></html>
)__html__";
  return page;
}

}  // namespace knowteam::wumpus
