{
  "id": 100,
  "name": "Tidy",
  "comment": "Walk the flat; whoever can carry brings back what is misplaced.",
  "masterPlan": true,
  "utilityThreshold": 0.1,
  "blackboard": [],
  "variables": [],
  "preCondition": null,
  "runtimeCondition": null,
  "entryPoints": [
    {"id": 101, "name": "", "comment": "", "task": "tasks.tsk#2", "state": 110, "plan": 100,
     "minCardinality": 1, "maxCardinality": 3, "successRequired": false},
    {"id": 102, "name": "", "comment": "", "task": "tasks.tsk#3", "state": 111, "plan": 100,
     "minCardinality": 0, "maxCardinality": 1, "successRequired": false}
  ],
  "states": [
    {"id": 110, "name": "Patrolling", "comment": "", "type": "State", "parentPlan": 100, "entryPoint": 101,
     "confAbstractPlanWrappers": [
       {"id": 113, "name": "", "comment": "", "abstractPlan": "Patrol.beh#20", "configuration": null,
        "keyMapping": {"input": [], "output": []}}
     ],
     "variableBindings": [], "inTransitions": [], "outTransitions": []},
    {"id": 111, "name": "Waiting", "comment": "until something is misplaced", "type": "State", "parentPlan": 100,
     "entryPoint": 102, "confAbstractPlanWrappers": [], "variableBindings": [],
     "inTransitions": [121], "outTransitions": [120]},
    {"id": 112, "name": "Carrying", "comment": "", "type": "State", "parentPlan": 100, "entryPoint": null,
     "confAbstractPlanWrappers": [
       {"id": 114, "name": "", "comment": "", "abstractPlan": "Carry.pml#200", "configuration": null,
        "keyMapping": {"input": [], "output": []}}
     ],
     "variableBindings": [], "inTransitions": [120], "outTransitions": [121]}
  ],
  "transitions": [
    {"id": 120, "name": "SomethingMisplaced", "comment": "", "inState": 111, "outState": 112,
     "condition": "conditions.cnd#12", "synchronisation": null, "keyMapping": {"input": [], "output": []}},
    {"id": 121, "name": "Delivered", "comment": "", "inState": 112, "outState": 111,
     "condition": "conditions.cnd#11", "synchronisation": null, "keyMapping": {"input": [], "output": []}}
  ],
  "synchronisations": []
}
