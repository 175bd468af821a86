using UnityEngine;

// Only parts, no Orphan.cs: Unity finds no script asset for it.
public partial class Orphan : MonoBehaviour
{
}
