{
  "id": 200,
  "name": "Serve",
  "comment": "Waits for a transport task, carries it out, waits for the next (service-robot-ai Serve)",
  "masterPlan": false,
  "utilityThreshold": 0.1,
  "blackboard": [],
  "variables": [],
  "preCondition": null,
  "runtimeCondition": null,
  "entryPoints": [
    {
      "id": 201,
      "name": "",
      "comment": "",
      "task": "tasks.tsk#2",
      "state": 210,
      "plan": 200,
      "minCardinality": 0,
      "maxCardinality": 1,
      "successRequired": false
    }
  ],
  "states": [
    {
      "id": 210,
      "name": "WaitForTask",
      "comment": "",
      "type": "State",
      "parentPlan": 200,
      "entryPoint": 201,
      "confAbstractPlanWrappers": [
        {
          "id": 1002,
          "name": "",
          "comment": "",
          "abstractPlan": "WaitForTask.beh#20",
          "configuration": null
        }
      ],
      "variableBindings": [],
      "inTransitions": [
        221
      ],
      "outTransitions": [
        220
      ]
    },
    {
      "id": 211,
      "name": "Transport",
      "comment": "",
      "type": "State",
      "parentPlan": 200,
      "entryPoint": null,
      "confAbstractPlanWrappers": [
        {
          "id": 1003,
          "name": "",
          "comment": "",
          "abstractPlan": "Transport.pml#300",
          "configuration": null
        }
      ],
      "variableBindings": [],
      "inTransitions": [
        220
      ],
      "outTransitions": [
        221
      ]
    }
  ],
  "transitions": [
    {
      "id": 220,
      "name": "TaskAssigned",
      "comment": "",
      "inState": 210,
      "outState": 211,
      "condition": "conditions.cnd#11",
      "synchronisation": null,
      "keyMapping": {
        "input": [],
        "output": []
      }
    },
    {
      "id": 221,
      "name": "TaskFinished",
      "comment": "",
      "inState": 211,
      "outState": 210,
      "condition": "conditions.cnd#12",
      "synchronisation": null,
      "keyMapping": {
        "input": [],
        "output": []
      }
    }
  ],
  "synchronisations": []
}
