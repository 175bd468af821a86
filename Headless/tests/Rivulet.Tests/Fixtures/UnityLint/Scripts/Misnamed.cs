using UnityEngine;

public class SomethingElse : MonoBehaviour
{
}
