{
  "id": 200,
  "name": "Carry",
  "comment": "Find a drop point near the shelf where the thing belongs (CSP), carry the thing there.",
  "masterPlan": false,
  "utilityThreshold": 0.1,
  "blackboard": [],
  "variables": [
    {"id": 201, "name": "X", "comment": "drop point, metres", "variableType": "double"},
    {"id": 202, "name": "Y", "comment": "drop point, metres", "variableType": "double"}
  ],
  "preCondition": null,
  "runtimeCondition": {"id": 210, "name": "NearTheShelf", "comment": "CSP: within a metre of the shelf at (3, 4), as far left as possible",
                       "conditionString": "X in [0, 10]; Y in [0, 10]; (X - 3)^2 + (Y - 4)^2 <= 1; maximise -X",
                       "pluginName": "CSP", "enabled": true, "variables": [201, 202], "quantifiers": []},
  "entryPoints": [
    {"id": 203, "name": "", "comment": "", "task": "tasks.tsk#3", "state": 220, "plan": 200,
     "minCardinality": 1, "maxCardinality": 1, "successRequired": true}
  ],
  "states": [
    {"id": 220, "name": "Plan", "comment": "", "type": "State", "parentPlan": 200, "entryPoint": 203,
     "confAbstractPlanWrappers": [
       {"id": 223, "name": "", "comment": "", "abstractPlan": "SolveQuery.beh#30", "configuration": null,
        "keyMapping": {"input": [{"childKey": "solver", "parentKey": null, "value": "csp"},
                                 {"childKey": "variables", "parentKey": null, "value": "X, Y"},
                                 {"childKey": "output", "parentKey": null, "value": "dropAt"},
                                 {"childKey": "world", "parentKey": null, "value": true}],
                       "output": []}}
     ],
     "variableBindings": [], "inTransitions": [], "outTransitions": [230]},
    {"id": 221, "name": "Move", "comment": "", "type": "State", "parentPlan": 200, "entryPoint": null,
     "confAbstractPlanWrappers": [
       {"id": 224, "name": "", "comment": "", "abstractPlan": "Carry.beh#21", "configuration": null,
        "keyMapping": {"input": [{"childKey": "seconds", "parentKey": null, "value": 2}], "output": []}}
     ],
     "variableBindings": [], "inTransitions": [230], "outTransitions": [231]},
    {"id": 222, "name": "Done", "comment": "", "type": "TerminalState", "success": true, "parentPlan": 200,
     "entryPoint": null, "postCondition": null, "confAbstractPlanWrappers": [], "variableBindings": [],
     "inTransitions": [231], "outTransitions": []}
  ],
  "transitions": [
    {"id": 230, "name": "Planned", "comment": "", "inState": 220, "outState": 221,
     "condition": "conditions.cnd#11", "synchronisation": null, "keyMapping": {"input": [], "output": []}},
    {"id": 231, "name": "Carried", "comment": "", "inState": 221, "outState": 222,
     "condition": "conditions.cnd#11", "synchronisation": null, "keyMapping": {"input": [], "output": []}}
  ],
  "synchronisations": []
}
