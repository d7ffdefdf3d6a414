{
  "id": 100,
  "name": "Mark",
  "comment": "The fixture plugins' plan: WriteMark writes a mark on the world blackboard, MarkWritten sees it.",
  "masterPlan": true,
  "utilityThreshold": 0.1,
  "blackboard": [],
  "variables": [],
  "preCondition": null,
  "runtimeCondition": null,
  "entryPoints": [
    {"id": 101, "name": "", "comment": "", "task": "tasks.tsk#2", "state": 110, "plan": 100,
     "minCardinality": 0, "maxCardinality": 1, "successRequired": true}
  ],
  "states": [
    {"id": 110, "name": "Write", "comment": "", "type": "State", "parentPlan": 100, "entryPoint": 101,
     "confAbstractPlanWrappers": [
       {"id": 111, "name": "", "comment": "", "abstractPlan": "WriteMark.beh#20", "configuration": null,
        "keyMapping": {"input": [{"childKey": "value", "parentKey": null, "value": "from the plan"}], "output": []}}
     ],
     "variableBindings": [], "inTransitions": [], "outTransitions": [120]},
    {"id": 112, "name": "Done", "comment": "", "type": "TerminalState", "success": true, "parentPlan": 100,
     "entryPoint": null, "postCondition": null, "confAbstractPlanWrappers": [], "variableBindings": [],
     "inTransitions": [120], "outTransitions": []}
  ],
  "transitions": [
    {"id": 120, "name": "Marked", "comment": "", "inState": 110, "outState": 112,
     "condition": "conditions.cnd#31", "synchronisation": null, "keyMapping": {"input": [], "output": []}}
  ],
  "synchronisations": []
}
