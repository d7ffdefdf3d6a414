{
  "id": 100,
  "name": "Coffee",
  "comment": "Find a cup, bring it, done.",
  "masterPlan": true,
  "utilityThreshold": 0.1,
  "blackboard": [],
  "variables": [],
  "preCondition": null,
  "runtimeCondition": null,
  "entryPoints": [
    {"id": 101, "name": "", "comment": "", "task": "tasks.tsk#2", "state": 110, "plan": 100,
     "minCardinality": 0, "maxCardinality": 5, "successRequired": true}
  ],
  "states": [
    {"id": 110, "name": "Search", "comment": "", "type": "State", "parentPlan": 100, "entryPoint": 101,
     "confAbstractPlanWrappers": [
       {"id": 111, "name": "", "comment": "", "abstractPlan": "RunFor.beh#20",
        "configuration": null,
        "keyMapping": {"input": [{"childKey": "seconds", "parentKey": null, "value": 0.5}], "output": []}}
     ],
     "variableBindings": [], "inTransitions": [], "outTransitions": [120]},
    {"id": 112, "name": "Deliver", "comment": "", "type": "State", "parentPlan": 100, "entryPoint": null,
     "confAbstractPlanWrappers": [
       {"id": 113, "name": "", "comment": "", "abstractPlan": "Deliver.pml#200", "configuration": null}
     ],
     "variableBindings": [], "inTransitions": [120], "outTransitions": [121]},
    {"id": 114, "name": "Served", "comment": "", "type": "TerminalState", "success": true, "parentPlan": 100,
     "entryPoint": null, "postCondition": null, "confAbstractPlanWrappers": [], "variableBindings": [],
     "inTransitions": [121], "outTransitions": []}
  ],
  "transitions": [
    {"id": 120, "name": "CupFound", "comment": "", "inState": 110, "outState": 112,
     "condition": "conditions.cnd#11", "synchronisation": null, "keyMapping": {"input": [], "output": []}},
    {"id": 121, "name": "Delivered", "comment": "", "inState": 112, "outState": 114,
     "condition": "conditions.cnd#11", "synchronisation": null, "keyMapping": {"input": [], "output": []}}
  ],
  "synchronisations": []
}
