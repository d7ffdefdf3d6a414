{
  "id": 500,
  "name": "Formalisms",
  "comment": "One condition per constraint formalism: C++ code, CSP expression, ASP (code generation test).",
  "masterPlan": true,
  "utilityThreshold": 0.1,
  "blackboard": [],
  "variables": [
    {"id": 501, "name": "X", "comment": "", "variableType": "double"},
    {"id": 502, "name": "Y", "comment": "", "variableType": "double"}
  ],
  "preCondition": {"id": 510, "name": "Reachable", "comment": "", "conditionString": "X within the arm's reach",
                   "pluginName": "DefaultPlugin", "enabled": true, "variables": [501], "quantifiers": []},
  "runtimeCondition": {"id": 511, "name": "Near", "comment": "",
                       "conditionString": "X in [0, 10]; Y in [0, 10]; (X - 3)^2 + Y^2 <= 4",
                       "pluginName": "CSP", "enabled": true, "variables": [501, 502], "quantifiers": []},
  "entryPoints": [
    {"id": 503, "name": "", "comment": "", "task": "tasks.tsk#2", "state": 520, "plan": 500,
     "minCardinality": 0, "maxCardinality": 1, "successRequired": true}
  ],
  "states": [
    {"id": 520, "name": "Look", "comment": "", "type": "State", "parentPlan": 500, "entryPoint": 503,
     "confAbstractPlanWrappers": [], "variableBindings": [], "inTransitions": [], "outTransitions": [530]},
    {"id": 521, "name": "Seen", "comment": "", "type": "TerminalState", "success": true, "parentPlan": 500,
     "entryPoint": null, "postCondition": null, "confAbstractPlanWrappers": [], "variableBindings": [],
     "inTransitions": [530], "outTransitions": []}
  ],
  "transitions": [
    {"id": 530, "name": "ToSeen", "comment": "", "inState": 520, "outState": 521,
     "condition": "conditions.cnd#540", "synchronisation": null, "keyMapping": {"input": [], "output": []}}
  ],
  "synchronisations": []
}
