# alpha: one robot of the tidy-up team (docs/formats/agent-config.md; paths are relative to
# this file). `knowteam agent --config alpha.yaml` runs it alone; team.yaml runs all three.
identity: keys/alpha.id
journal: state/alpha.journal          # what people taught alpha; kept across restarts
programs: [kb/tidy.lp]

plans:
  folders: plans
  master: Tidy
  frequency: 10
  capabilities:
    arm: "yes"

network:                              # the team: engine messages over ZeroMQ
  bind: [tcp://127.0.0.1:7101]
  peers: [tcp://127.0.0.1:7102, tcp://127.0.0.1:7103]

# Speech acts: alice teaches and commands with `knowteam teach`.
inbox: tcp://127.0.0.1:7201
outbox: tcp://127.0.0.1:7301
peers:
  - {identity: keys/alice.pub, role: human}
teachers: [alice]

plugins: [plugin/build/libtidyup.so]

worldModel:
  buffers:
    - {name: position, capacity: 4}
    - {name: sightings, capacity: 32, maxAgeSeconds: 10}
    - {name: delivered, capacity: 8}
  nodes:
    - name: eyes
      type: watcher                    # the plugin's node: what alpha sees where it is
      inputs: [position]
      outputs: [sightings]
      params:
        things: {cup1: bedroom, cup2: kitchen, book1: hall}
    - {name: seen, type: external, buffer: sightings, key: thing, atom: "seen({thing},{room})"}
    - {name: done, type: external, buffer: delivered, key: thing, atom: "delivered({thing})"}
    - {name: wanted, type: external, buffer: commands, key: number, atom: "wanted({thing},{to})"}
