{
  "id": 200,
  "name": "Deliver",
  "comment": "Carry the cup to the person; success once it is handed over.",
  "masterPlan": false,
  "utilityThreshold": 0.1,
  "blackboard": [],
  "variables": [],
  "preCondition": null,
  "runtimeCondition": null,
  "entryPoints": [
    {"id": 201, "name": "", "comment": "", "task": "tasks.tsk#3", "state": 210, "plan": 200,
     "minCardinality": 0, "maxCardinality": 1, "successRequired": true}
  ],
  "states": [
    {"id": 210, "name": "Carry", "comment": "", "type": "State", "parentPlan": 200, "entryPoint": 201,
     "confAbstractPlanWrappers": [
       {"id": 211, "name": "", "comment": "", "abstractPlan": "RunFor.beh#20",
        "configuration": {"name": "short", "parameters": {"seconds": 0.3}}}
     ],
     "variableBindings": [], "inTransitions": [], "outTransitions": [220]},
    {"id": 212, "name": "Handed", "comment": "", "type": "TerminalState", "success": true, "parentPlan": 200,
     "entryPoint": null, "postCondition": null, "confAbstractPlanWrappers": [], "variableBindings": [],
     "inTransitions": [220], "outTransitions": []}
  ],
  "transitions": [
    {"id": 220, "name": "HandedOver", "comment": "", "inState": 210, "outState": 212,
     "condition": "conditions.cnd#11", "synchronisation": null, "keyMapping": {"input": [], "output": []}}
  ],
  "synchronisations": []
}
